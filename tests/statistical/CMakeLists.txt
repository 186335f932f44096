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
# statistical_paper_nees PASSES since session 3 (no longer WILL_FAIL), bounds unchanged: heading was fixed in
#   session 2 (gyro-bias covariance of the static initialisation, the presets' IMU noise model); position was
#   optimistic with the white GNSS model (4.78-4.82 vs the 4.813 upper bound: the sim's RTK FIX error is half
#   Gauss-Markov, tau 60 s, and a white model averages it down) and is 2.75-2.95 with the EKF's GNSS-error
#   states (estimator.ekf.estimate_gnss_error, default on; estimator/docs/math.md).
#   The LIO velocity update also uses the LIO's velocity covariance inflated for its time correlation
#   (session 3, estimator/docs/math.md "LIO covariances"); with both changes the check passes (see results/README.md).
set_tests_properties(statistical_paper_winta_vs_baseline PROPERTIES WILL_FAIL TRUE)
