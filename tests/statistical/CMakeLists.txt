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
#   winta_vs_baseline (session 2, consistent filters): startup 0.9935 vs 0.9927 deg (p 7e-4), recovery
#     0.0324 vs 0.0329 deg (p 0.84): once the filter's yaw is modelled consistently the window adds ~nothing.
#   nees: HEADING now passes (session 1: 0.22-0.29 < 0.318; fixed by the gyro-bias covariance of the static
#     initialisation and the presets' IMU noise model: 0.54-0.88). POSITION NEES is now just ABOVE its upper
#     bound (winta_gil 4.824 vs 4.813, baseline 4.813, gnss_ins 4.53 on seq002_short): the sim's RTK FIX error
#     is half Gauss-Markov (tau 60 s) and the EKF treats it as white, so it averages it down (optimistic).
#     The fix is a GNSS-error state in the EKF (open), not a larger bound.
#   nees (session 3, h1-lio-cov): PASSES again, expectation flipped: the LIO velocity update now uses the
#     LIO's velocity covariance inflated for its time correlation (estimator/docs/math.md, "LIO
#     covariances"); on seq002_short position NEES gnss_ins 4.529, baseline 4.453, winta_gil 4.460 < 4.813,
#     heading 0.39-0.54 > 0.318. gnss_ins (no LIO) is unchanged and 6 % under the bound: the white-RTK
#     optimism above is still there.
set_tests_properties(statistical_paper_winta_vs_baseline PROPERTIES WILL_FAIL TRUE)
