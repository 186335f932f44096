# Statistical regression tests of the paper suite (issue 8): fixed-seed `winta mc` batches of
# shortened paper scenarios, checked by paper_stats.py. Label `statistical`; together <= 10 min.
foreach(check winta_vs_baseline ablation golden nees)
  add_test(NAME statistical_paper_${check}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/paper_stats.py --winta $<TARGET_FILE:winta>
                   --check ${check} --work ${CMAKE_CURRENT_BINARY_DIR}/work)
  set_tests_properties(statistical_paper_${check} PROPERTIES LABELS statistical TIMEOUT 600
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# Known disagreements between the testbed and the paper, kept as live assertions rather than
# deleted or loosened: the check itself is unchanged (paired Wilcoxon p < 0.01 at startup AND
# recovery; mean heading NEES inside its 99 % chi-square bounds) and currently FAILS, so ctest
# expects failure. The moment the method or the filter changes so that the claim holds, these
# tests start "failing" and the expectation must be flipped here and in results/README.md.
#   winta_vs_baseline: startup gain 0.0006 deg (p 0.0096), recovery -15 % with p 0.0115 > 0.01.
# (nees failed in session 1 — heading NEES 0.22-0.29 < 0.318 — and passes since the gyro-bias covariance of
#  the static initialisation and the presets' IMU noise model were fixed: 0.37-0.54, see estimator/docs/math.md.)
set_tests_properties(statistical_paper_winta_vs_baseline PROPERTIES WILL_FAIL TRUE)
