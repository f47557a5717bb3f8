# Built only with clang and -DHIGHWAYS_FUZZ=ON (see `make fuzz`).
add_executable(scenario_fuzz scenario_fuzz.cpp)
target_compile_options(scenario_fuzz PRIVATE ${HIGHWAYS_WARNINGS} -fsanitize=fuzzer,address,undefined)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(scenario_fuzz PRIVATE highways_planning)
