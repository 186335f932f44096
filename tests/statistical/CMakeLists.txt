# Statistical regression tests of the paper suite: fixed-seed `winta mc` batches of shortened
# paper scenarios, checked by paper_stats.py against bands from large reference batches
# (tests/statistical/reference/, README.md there says how each was made and what moved it).
# Label `statistical`. Every check asserts the measured state; none is expected to fail.
# The checks share one work directory with --reuse-batch: winta_helps and ablation ask for the same
# batch (street02_short, 16 runs, 60 deg prior), which runs once per ctest invocation. The
# fixture empties the directory first, so a batch is never carried over from an earlier build; the
# resource lock keeps ctest -j from starting the second of the two while the first runs the batch
# (it would only wait on paper_stats.py's file lock, holding a ctest slot). The consistency check
# bounds the NEES on a short version of every analog and reuses the golden batch (street02_short,
# 8 runs) and the nees batch (seq002_short, 16 runs) in the same way.
set(_paper_work ${CMAKE_CURRENT_BINARY_DIR}/work)
add_test(NAME statistical_paper_work_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${_paper_work})
set_tests_properties(statistical_paper_work_clean PROPERTIES LABELS statistical FIXTURES_SETUP paper_work)
foreach(check winta_helps winta_equal ablation golden nees consistency)
  add_test(NAME statistical_paper_${check}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paper_stats.py --winta $<TARGET_FILE:winta>
                   --check ${check} --work ${_paper_work} --reuse-batch)
  set_tests_properties(statistical_paper_${check} PROPERTIES LABELS statistical TIMEOUT 600
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} FIXTURES_REQUIRED paper_work)
endforeach()
set_tests_properties(statistical_paper_winta_helps statistical_paper_ablation PROPERTIES RESOURCE_LOCK paper_street02_60deg)
set_tests_properties(statistical_paper_golden PROPERTIES RESOURCE_LOCK paper_street02_8runs)
set_tests_properties(statistical_paper_nees PROPERTIES RESOURCE_LOCK paper_seq002_16runs)
set_tests_properties(statistical_paper_consistency PROPERTIES RESOURCE_LOCK "paper_street02_8runs;paper_seq002_16runs")
