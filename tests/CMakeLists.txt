find_package(GTest REQUIRED)
# Debian's interpreter carries the numpy/matplotlib/vtk/h5py packages the tools need.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Unit tests: one executable per subsystem folder under tests/unit/<subsystem>/.
# Integration tests (short physical runs) live in tests/integration/ and are labelled.
# Extra arguments are further test properties; without them a test runs with one OpenMP
# thread. ctest runs two tests at once on two cores, the gas and the coupler take every thread
# there is, and a thread spinning at a barrier while the other test held the core slowed two
# such tests from 23 s to over 900 s. The tests of thread counts set theirs themselves.
function(rodbed_test_dir dir libs label)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  string(REPLACE "/" "_" exe test_${dir})
  add_executable(${exe} ${srcs} ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_main_mpi.cpp)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${exe} PRIVATE ${libs} GTest::gtest hypre::hypre rodbed_options)
  target_compile_definitions(${exe} PRIVATE RODBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                            RODBED_BINARY="$<TARGET_FILE:rodbed>")
  if(RODBED_SANITIZE)
    # Runs the test binary through `cmake -E env` with the sanitizers' settings, both when the
    # tests are listed at build time and when ctest runs them.
    set_property(TARGET ${exe} PROPERTY CROSSCOMPILING_EMULATOR
                 ${CMAKE_COMMAND} -E env ${RODBED_SANITIZER_ENVIRONMENT})
  endif()
  set(properties ${ARGN})
  if(NOT properties)
    set(properties ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
  gtest_discover_tests(${exe} PROPERTIES LABELS ${label} ${properties} DISCOVERY_TIMEOUT 60)
endfunction()

include(GoogleTest)
rodbed_test_dir(unit/core rodbed_core unit)
rodbed_test_dir(unit/case rodbed_case unit)
rodbed_test_dir(unit/shape rodbed_shape unit)
rodbed_test_dir(unit/parallel rodbed_parallel unit)
rodbed_test_dir(unit/dem rodbed_dem unit)
rodbed_test_dir(unit/cfd rodbed_cfd unit)
rodbed_test_dir(unit/coupling rodbed_coupling unit)
rodbed_test_dir(unit/io rodbed_io unit)
# The analysis tests compare its recomputed void fraction with the coupling's deposition.
rodbed_test_dir(unit/analysis "rodbed_analysis;rodbed_coupling" unit)
rodbed_test_dir(unit/setup rodbed_setup unit)
rodbed_test_dir(integration rodbed_sim integration)
# Fault injection: damaged checkpoints, full disks, failed writes (docs/faults.md). OpenMP
# threads sleep rather than spin at barriers, so the two-thread runs keep their speed on a
# loaded machine.
rodbed_test_dir(faults rodbed_sim faults ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)

# The particle field list (src/rodbed/dem/rod_fields.hpp): the DEM and the checkpoint code
# compiled again with the fields of field_list/extra_fields.hpp added, one line each, and
# linked only to layers that never see the particle store (so no object file meets a store of
# the other layout).
file(GLOB field_list_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/rodbed/dem/*.cpp)
list(APPEND field_list_sources
     ${PROJECT_SOURCE_DIR}/src/rodbed/io/atomic_file.cpp
     ${PROJECT_SOURCE_DIR}/src/rodbed/io/checkpoint_checks.cpp
     ${PROJECT_SOURCE_DIR}/src/rodbed/io/checkpoint_reader.cpp
     ${PROJECT_SOURCE_DIR}/src/rodbed/io/checkpoint_writer.cpp
     ${PROJECT_SOURCE_DIR}/src/rodbed/io/file_writes.cpp
     ${PROJECT_SOURCE_DIR}/src/rodbed/io/hdf5_handles.cpp)
add_executable(test_field_list field_list/test_field_list.cpp ${field_list_sources}
                               ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_main_mpi.cpp)
target_include_directories(test_field_list PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                   ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(test_field_list PRIVATE
                           RODBED_EXTRA_FIELDS_HEADER="field_list/extra_fields.hpp")
target_link_libraries(test_field_list PRIVATE rodbed_shape rodbed_case rodbed_cfd HDF5::HDF5
                                              GTest::gtest rodbed_options)
gtest_discover_tests(test_field_list PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# Command-line tests: malformed case files must give exit code 2 and name the file and key.
add_test(NAME cli.bad_cases
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_bad_cases.py
                 $<TARGET_FILE:rodbed> ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_cases
                 --docs ${PROJECT_SOURCE_DIR}/docs/faults.md)
add_test(NAME cli.help_version_info
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_cli.py
                 $<TARGET_FILE:rodbed> ${PROJECT_SOURCE_DIR})
# `rodbed decompose` on the packed small bed (docs/parallel.md).
add_test(NAME cli.decompose
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_decompose.py
                 $<TARGET_FILE:rodbed> ${PROJECT_SOURCE_DIR})
# tools/campaign.py, the study's resumable campaign (docs/validation.md), on a tiny sweep.
add_test(NAME cli.campaign
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_campaign.py
                 $<TARGET_FILE:rodbed> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.bad_cases cli.help_version_info cli.decompose cli.campaign PROPERTIES
                     LABELS cli)

# Faults a user can cause from the command line, one script per kind (tests/cli/check_*.py),
# each on a small case that runs in seconds.
foreach(check threads_range output_lock signals sweep_resume run_checks)
  add_test(NAME cli.${check}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_${check}.py
                   $<TARGET_FILE:rodbed>)
  set_tests_properties(cli.${check} PROPERTIES LABELS "cli;faults" TIMEOUT 300)
endforeach()

# Plotting scripts: each tools/plot_*.py and tools/report.py on synthetic tables.
add_test(NAME tools.plots
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/analysis/check_plots.py
                 ${PROJECT_SOURCE_DIR}/tools)
add_test(NAME tools.batch_means
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/unit/analysis/check_batch_means.py
                 ${PROJECT_SOURCE_DIR}/tools)
add_test(NAME tools.minimum_fluidisation
         COMMAND ${Python3_EXECUTABLE}
                 ${CMAKE_CURRENT_SOURCE_DIR}/unit/analysis/check_minimum_fluidisation.py
                 ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(tools.plots tools.batch_means tools.minimum_fluidisation PROPERTIES LABELS
                     tools)
if(RODBED_SANITIZE)  # the command-line tests run the sanitized rodbed
  set_tests_properties(cli.bad_cases cli.help_version_info cli.threads_range cli.output_lock
                       cli.signals cli.sweep_resume cli.run_checks cli.decompose cli.campaign
                       PROPERTIES
                       ENVIRONMENT "${RODBED_SANITIZER_ENVIRONMENT}")
endif()

# Runs over several processes: tests/mpi/ on 1 to 4 ranks of mpiexec (oversubscribed: the tests
# compare with one process, not time). Every rank runs every test; a test fails on any rank.
file(GLOB mpi_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mpi/*.cpp)
add_executable(test_mpi ${mpi_sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/gtest_main_mpi.cpp)
target_include_directories(test_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_mpi PRIVATE rodbed_sim GTest::gtest hypre::hypre rodbed_options)
target_compile_definitions(test_mpi PRIVATE RODBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
foreach(np 1 2 3 4)
  add_test(NAME mpi.ranks${np}
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe ${MPIEXEC_NUMPROC_FLAG} ${np}
                   $<TARGET_FILE:test_mpi>)
  set_tests_properties(mpi.ranks${np} PROPERTIES LABELS mpi TIMEOUT 900 ENVIRONMENT
    "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;OMP_WAIT_POLICY=PASSIVE")
endforeach()
# `mpirun rodbed run`: restarts at other process counts, one set of files, errors on all ranks.
add_test(NAME mpi.cli_runs
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_mpi_runs.py
                 $<TARGET_FILE:rodbed> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:test_mpi>)
set_tests_properties(mpi.cli_runs PROPERTIES LABELS "mpi;cli" TIMEOUT 900)
