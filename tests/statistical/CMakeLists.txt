# Statistical regression tests of the paper suite: fixed-seed `winta mc` batches of shortened
# paper scenarios, checked by paper_stats.py against bands from large reference batches
# (tests/statistical/reference/, README.md there says how each was made and what moved it).
# Label `statistical`. Every check asserts the measured state; none is expected to fail.
foreach(check winta_helps winta_equal ablation golden nees)
  add_test(NAME statistical_paper_${check}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paper_stats.py --winta $<TARGET_FILE:winta>
                   --check ${check} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(statistical_paper_${check} PROPERTIES LABELS statistical TIMEOUT 600
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()
