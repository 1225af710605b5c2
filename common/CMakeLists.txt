# Small pieces every process shares: the one log format, atomic file output.
add_library(lost_common STATIC src/files.cpp src/log.cpp src/process.cpp src/rejection_digest.cpp)
add_library(lost::common ALIAS lost_common)
target_include_directories(lost_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(lost_common PUBLIC spdlog::spdlog CLI11::CLI11 PRIVATE $<BUILD_INTERFACE:lost::warnings>)
# The tools' --version (and their man pages) say the project's version.
target_compile_definitions(lost_common PUBLIC LOST_VERSION="${PROJECT_VERSION}")
