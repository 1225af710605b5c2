# Project code is warning-free under these flags; generated code does not link this.
add_library(lost_warnings INTERFACE)
add_library(lost::warnings ALIAS lost_warnings)
target_compile_options(lost_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Werror)
