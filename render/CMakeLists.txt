file(GLOB HIGHWAYS_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(HIGHWAYS_RENDER_SOURCES)
  highways_library(highways_render SOURCES ${HIGHWAYS_RENDER_SOURCES} DEPS highways_core PkgConfig::STB Threads::Threads
    ${CMAKE_DL_LIBS})
  # OSMesa's headers only: libOSMesa (and with it Mesa and LLVM) is loaded with dlopen when a frame is first drawn
  # (render/gl_api.cpp), so processes that never render do not pay for mapping it.
  target_include_directories(highways_render PRIVATE $<TARGET_PROPERTY:PkgConfig::OSMESA,INTERFACE_INCLUDE_DIRECTORIES>)
else()
  add_library(highways_render INTERFACE)
endif()
