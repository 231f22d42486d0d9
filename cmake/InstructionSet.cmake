# Compiler flags for RODBED_ARCH. The DEM contact loop needs about 30 % fewer instructions with
# AVX2 and FMA (x86-64-v3) than with baseline x86-64 (BENCHMARKS.md), so `auto` uses them when the
# build machine has them. `native` also allows AVX-512, which valgrind cannot run.
#
# Eigen's alignment is fixed at 16 bytes for every setting, so objects built with different
# flags (a library and a program that links it) agree on the layout of Eigen members.
include(CheckCXXSourceRuns)

function(rodbed_instruction_set_flags out)
  add_compile_definitions(EIGEN_MAX_ALIGN_BYTES=16)
  set(arch "${RODBED_ARCH}")
  if(arch STREQUAL "auto")
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    check_cxx_source_runs([=[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
               __builtin_cpu_supports("bmi2") ? 0 : 1;
      }]=] RODBED_HOST_HAS_X86_64_V3)
    if(RODBED_HOST_HAS_X86_64_V3)
      set(arch "x86-64-v3")
    else()
      set(arch "baseline")
    endif()
  endif()
  if(arch STREQUAL "baseline")
    set(flags "")
  elseif(arch STREQUAL "x86-64-v3" OR arch STREQUAL "native")
    set(flags "-march=${arch}")
  else()
    message(FATAL_ERROR "RODBED_ARCH=${RODBED_ARCH}: expected auto, x86-64-v3, native or baseline")
  endif()
  message(STATUS "rodbed instruction set: ${arch}")
  set(${out} "${flags}" PARENT_SCOPE)
endfunction()
