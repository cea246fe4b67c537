# The one executable. Each subcommand lives in its own app/cmd_<name>.cpp and registers
# itself with the registry (command.h); main.cpp only parses and dispatches.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(manifold main.cpp command.cpp progress.cpp mission_cli.cpp ${command_sources})
target_include_directories(manifold PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(app_deps manifold::common CLI11::CLI11 spdlog::spdlog)
foreach(module geometry scan grid matching graph optimization slam mapping exploration usarsim sim sim_server io
               station)
  if(TARGET manifold_${module})
    list(APPEND app_deps manifold::${module})
  endif()
endforeach()
target_link_libraries(manifold PRIVATE ${app_deps})
