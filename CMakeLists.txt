cmake_minimum_required(VERSION 3.25)
project(rodbed VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RODBED_WERROR "Treat warnings as errors" OFF)
option(RODBED_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(RODBED_BUILD_TESTS "Build the test suite" ON)
option(RODBED_BUILD_BENCH "Build the benchmarks" ON)
set(RODBED_ARCH "auto" CACHE STRING
  "Instruction set: auto (x86-64-v3 where the build machine has AVX2 and FMA), x86-64-v3, native, or baseline")
set_property(CACHE RODBED_ARCH PROPERTY STRINGS auto x86-64-v3 native baseline)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(HDF5 REQUIRED COMPONENTS C)
find_path(HYPRE_INCLUDE_DIR HYPRE_struct_ls.h PATH_SUFFIXES hypre REQUIRED)
find_library(HYPRE_LIBRARY NAMES HYPRE REQUIRED)
add_library(hypre::hypre INTERFACE IMPORTED)
target_include_directories(hypre::hypre INTERFACE ${HYPRE_INCLUDE_DIR})
target_link_libraries(hypre::hypre INTERFACE ${HYPRE_LIBRARY} MPI::MPI_C)
# Only the C API of MPI is used.
target_compile_definitions(hypre::hypre INTERFACE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)

# Common warning and optimisation flags for every project target.
add_library(rodbed_options INTERFACE)
target_compile_options(rodbed_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${RODBED_WERROR}>:-Werror>)
include(cmake/InstructionSet.cmake)
rodbed_instruction_set_flags(RODBED_ARCH_FLAGS)
target_compile_options(rodbed_options INTERFACE ${RODBED_ARCH_FLAGS})
if(RODBED_SANITIZE)
  # Undefined behaviour stops the program (a finding fails its test) instead of being printed.
  target_compile_options(rodbed_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(rodbed_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined)
  # The sanitizers' settings for every test (and the test discovery at build time): Open MPI's
  # own allocations suppressed for LeakSanitizer, which needs whole allocation stacks (the
  # libraries have no frame pointers, so the fast unwinder stops in them and the suppressions
  # could not see them); stack traces for UBSan. Same as the sanitize preset's environment.
  set(RODBED_SANITIZER_ENVIRONMENT
    "ASAN_OPTIONS=fast_unwind_on_malloc=0"
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/support/lsan-suppressions.txt:print_suppressions=0"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
endif()

add_subdirectory(src/rodbed)
add_subdirectory(apps/rodbed)

if(RODBED_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(RODBED_BUILD_BENCH)
  add_subdirectory(bench)
endif()
