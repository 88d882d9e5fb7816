# Google Benchmark programs, one per file: bench/LAYER_NAME_bench.cpp links
# lookout_LAYER. Figures go to bench/RESULTS.md.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${sources})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX MATCH "^[a-z]+" layer ${name})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE lookout_${layer} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    LOOKOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOOKOUT_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endforeach()
