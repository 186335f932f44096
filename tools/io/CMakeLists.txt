# winta_io: file formats users already have (KF-GINS, RTKLIB .pos/.tag, TUM/ov_eval, PCD), the
# rtklibexplorer real car log, and crash-safe output (atomic files, durable line appends).
add_library(winta_io STATIC
  atomic_file.cpp
  gps_time.cpp
  input_error.cpp
  kfgins.cpp
  pcd.cpp
  pcd_directory.cpp
  rtklib_pos.cpp
  rtklib_tag.cpp
  rtklibexplorer_log.cpp
  text_parse.cpp
  tum.cpp
)
winta_target_defaults(winta_io)
target_link_libraries(winta_io PUBLIC winta_core Eigen3::Eigen)
