# Consumer of an installed ffcore: what a downstream project writes.
# Configure with -DCMAKE_PREFIX_PATH=<ffcore install prefix>; run.sh drives it.
cmake_minimum_required(VERSION 3.16)
project(ffcore_consumer LANGUAGES C)

find_package(ffcore REQUIRED)
message(STATUS "ffcore ${ffcore_VERSION} found in ${ffcore_DIR} (FFCORE_REAL=${FFCORE_REAL})")

add_executable(ffcore_consumer main.c)
set_target_properties(ffcore_consumer PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
target_link_libraries(ffcore_consumer PRIVATE ffcore::ffcore)
