# Google Benchmark targets: performance targets are measured here, never in unit tests.
add_executable(packing_bench packing_bench.cpp)
target_link_libraries(packing_bench PRIVATE graspack::packing graspack::instances benchmark::benchmark graspack_warnings)
add_executable(vision_bench vision_bench.cpp)
target_link_libraries(vision_bench PRIVATE graspack::vision benchmark::benchmark graspack_warnings)
add_executable(grasp_bench grasp_bench.cpp)
target_link_libraries(grasp_bench PRIVATE graspack::grasp benchmark::benchmark graspack_warnings)
add_executable(executor_bench executor_bench.cpp)
target_link_libraries(executor_bench PRIVATE graspack::executor benchmark::benchmark graspack_warnings)
