# One library per subsystem folder; dependencies point one way:
#   core <- parallel (processes, decomposition, halo exchanges and global reductions);
#   core <- case, core <- shape <- dem, core <- cfd, dem + cfd -> coupling;
#   dem + cfd -> io; dem + io -> setup, analysis; everything -> sim (the drivers the program calls)
function(rodbed_subsystem name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(sources)
    add_library(rodbed_${name} STATIC ${sources})
    target_include_directories(rodbed_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(rodbed_${name} PUBLIC ${ARG_DEPS} PRIVATE rodbed_options)
  else()  # header-only (or not yet populated) subsystem
    add_library(rodbed_${name} INTERFACE)
    target_include_directories(rodbed_${name} INTERFACE ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(rodbed_${name} INTERFACE ${ARG_DEPS})
  endif()
  add_library(rodbed::${name} ALIAS rodbed_${name})
endfunction()

rodbed_subsystem(core DEPS Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)
target_compile_definitions(rodbed_core PUBLIC RODBED_VERSION="${PROJECT_VERSION}")
rodbed_subsystem(parallel DEPS rodbed_core MPI::MPI_C)
# Only the C API of MPI is used.
target_compile_definitions(rodbed_parallel PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
rodbed_subsystem(shape DEPS rodbed_core)
rodbed_subsystem(case DEPS rodbed_shape yaml-cpp)

rodbed_subsystem(dem DEPS rodbed_shape rodbed_case rodbed_parallel)
rodbed_subsystem(cfd DEPS rodbed_core rodbed_case rodbed_parallel hypre::hypre)
rodbed_subsystem(coupling DEPS rodbed_dem rodbed_cfd)
rodbed_subsystem(io DEPS rodbed_dem rodbed_cfd HDF5::HDF5 nlohmann_json::nlohmann_json)
rodbed_subsystem(analysis DEPS rodbed_dem rodbed_io)
rodbed_subsystem(setup DEPS rodbed_dem rodbed_io)
rodbed_subsystem(sim DEPS rodbed_coupling rodbed_io rodbed_setup rodbed_analysis)
