include(GoogleTest)
# One test executable per source folder; every *_test.cpp below it is compiled in.
function(highways_test_dir dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cpp)
  if(NOT srcs)
    return()
  endif()
  string(REPLACE "/" "_" exe "${dir}_tests")
  add_executable(${exe} ${srcs})
  target_compile_options(${exe} PRIVATE ${HIGHWAYS_WARNINGS})
  target_link_libraries(${exe} PRIVATE highways_app GTest::gtest_main GTest::gmock)
  target_compile_definitions(${exe} PRIVATE
    HIGHWAYS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HIGHWAYS_BINARY="$<TARGET_FILE:highways>")
  add_dependencies(${exe} highways)
  gtest_discover_tests(${exe} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endfunction()
foreach(d core planning physics sim render app)
  highways_test_dir(${d})
endforeach()
# Google Benchmark microbenchmarks (not part of ctest): one plan() call per planner, tests/plan_bench
if(benchmark_FOUND)
  add_executable(plan_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/plan_bench.cpp)
  target_compile_options(plan_bench PRIVATE ${HIGHWAYS_WARNINGS})
  target_link_libraries(plan_bench PRIVATE highways_app benchmark::benchmark)
  # One Box2D backend step and Box2D alone at 625 and 10,000 vehicles: tests/box2d_bench
  add_executable(box2d_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/box2d_bench.cpp)
  target_compile_options(box2d_bench PRIVATE ${HIGHWAYS_WARNINGS})
  target_link_libraries(box2d_bench PRIVATE highways_app benchmark::benchmark)
  # One safety-monitor step on a running fleet at 625 and 10,000 vehicles: tests/monitor_bench
  add_executable(monitor_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/monitor_bench.cpp)
  target_compile_options(monitor_bench PRIVATE ${HIGHWAYS_WARNINGS})
  target_compile_definitions(monitor_bench PRIVATE HIGHWAYS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(monitor_bench PRIVATE highways_app benchmark::benchmark)
  # `cmake --build build --target micro_bench` builds the three; `make bench` builds and runs them.
  add_custom_target(micro_bench DEPENDS plan_bench box2d_bench monitor_bench)
endif()

# Documentation: every relative link (and #anchor) in README.md and docs/*.md resolves. The fixture holds one
# broken link, which the checker must report, so the checker itself can fail.
add_test(NAME docs.links COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.sh
  ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs)
add_test(NAME docs.links_detect_broken COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_links.sh
  ${CMAKE_CURRENT_SOURCE_DIR}/docs/broken_fixture/page.md)
set_tests_properties(docs.links_detect_broken PROPERTIES
  PASS_REGULAR_EXPRESSION "page.md:4: broken link missing_page.md .*1 of 3 relative links are broken")

# Mutants (tests/mutants/mutants.txt, run by `make mutants`): every mutant's find text still occurs exactly once in
# the source, so a refactor that moves the text fails here at once, not in the long run. The fixture holds a stale
# mutant, which the check must report.
add_test(NAME mutants.apply COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutants/run_mutants.sh --check)
add_test(NAME mutants.check_detects_stale COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutants/run_mutants.sh --check
  --list ${CMAKE_CURRENT_SOURCE_DIR}/mutants/stale_fixture.txt)
set_tests_properties(mutants.check_detects_stale PROPERTIES
  PASS_REGULAR_EXPRESSION "stale: 'this text is not in hub.cpp' occurs 0 times in src/core/hub.cpp.*1 of 1 do not apply")
