report_lib = static_library('osm_report', 'output_file.cpp', 'overlay.cpp', 'report.cpp',
  'report_page.cpp', 'video.cpp',
  include_directories : inc, dependencies : [sim_dep, behaviors_dep])
report_dep = declare_dependency(link_with : report_lib, include_directories : inc,
  dependencies : [sim_dep, behaviors_dep])
