# Google Benchmark programs for the hot kernels: bench/<name>_bench.cpp -> build/bin/<name>_bench.
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${bench_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_options(${name} PRIVATE ${ASIP_WARNINGS})
  target_link_libraries(${name} PRIVATE asip_harness benchmark::benchmark)
endforeach()
