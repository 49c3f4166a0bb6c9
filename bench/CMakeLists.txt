# One Google Benchmark executable per *_bench.cpp file.
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE featureatlas::pipeline benchmark::benchmark)
endforeach()

# Packs the charts of finished atlases (OBJ) again with a given packer section (packer figures).
add_executable(repack_atlas repack_atlas.cpp)
target_link_libraries(repack_atlas PRIVATE featureatlas::pipeline)

# Segments a mesh once and unfolds one of its charts alone (the large charts' starts, issue 20).
add_executable(chart_unfold chart_unfold.cpp)
target_link_libraries(chart_unfold PRIVATE featureatlas::pipeline)
