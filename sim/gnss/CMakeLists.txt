# winta_sim_gnss: RTK solution-state chain, state-specific errors, multipath, synthetic
# constellation with sky occlusion (ray query supplied by the caller).
add_library(winta_sim_gnss STATIC
  constellation.cpp
  false_fix.cpp
  gnss_generator.cpp
  gnss_options.cpp
  gnss_state_chain.cpp
)
winta_target_defaults(winta_sim_gnss)
target_link_libraries(winta_sim_gnss PUBLIC winta_core Eigen3::Eigen)
