file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rodbed ${app_sources})
target_link_libraries(rodbed PRIVATE rodbed_sim hypre::hypre CLI11::CLI11 rodbed_options)
# Plot and report scripts are run from the source tree.
target_compile_definitions(rodbed PRIVATE RODBED_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
