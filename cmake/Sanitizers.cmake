# The asan preset turns this on for every target, generated code included,
# so that the whole process is instrumented.
if(LOST_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
