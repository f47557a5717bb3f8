file(GLOB HIGHWAYS_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM HIGHWAYS_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
highways_library(highways_app SOURCES ${HIGHWAYS_APP_SOURCES}
  DEPS highways_sim highways_planning highways_physics highways_render CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
add_executable(highways main.cpp)
target_compile_options(highways PRIVATE ${HIGHWAYS_WARNINGS})
target_link_libraries(highways PRIVATE highways_app)
set_target_properties(highways PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
