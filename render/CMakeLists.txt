# OSMesa is not linked: render/gl_loader.cpp opens it when a frame is first
# drawn (see render/gl_api.hpp); only its headers are used here.
lookout_layer(render PUBLIC lookout_scenarios PRIVATE PNG::PNG Freetype::Freetype PkgConfig::CAIRO ${CMAKE_DL_LIBS})
target_include_directories(lookout_render PRIVATE ${OSMESA_INCLUDE_DIRS})
