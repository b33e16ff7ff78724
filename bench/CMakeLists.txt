# Benchmark programs: they print figures and are never part of the pass/fail suite.
add_executable(skeleton_bench skeleton_bench.cpp)
target_link_libraries(skeleton_bench PRIVATE myospace_skeleton myospace_warnings)

# CVODE strategies on a plant-shaped system (lib/sim; the link rule comes with myospace_sim)
add_executable(cvode_bench cvode_bench.cpp)
target_link_libraries(cvode_bench PRIVATE myospace_sim myospace_warnings)

# The plant and its integration on scalable synthetic chains (issue "Step 3" table)
add_executable(plant_bench plant_bench.cpp)
target_link_libraries(plant_bench PRIVATE myospace_sim myospace_warnings)

# Wrap surfaces per kind and a wrapped real model with and without its wrapping (issue "Step 7")
add_executable(wrap_bench wrap_bench.cpp)
target_link_libraries(wrap_bench PRIVATE myospace_sim myospace_convert myospace_warnings)

# Closed-loop real-time factors of task-level control (issue "Step 12")
add_executable(closed_loop_bench closed_loop_bench.cpp)
target_link_libraries(closed_loop_bench PRIVATE myospace_sim myospace_warnings)
target_compile_definitions(closed_loop_bench PRIVATE MYOSPACE_SOURCE_ROOT="${MYOSPACE_SOURCE_ROOT}")
