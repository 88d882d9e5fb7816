lookout_layer(render PUBLIC lookout_scenarios PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
