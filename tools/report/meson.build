report_sources = ['overlay.cpp', 'report.cpp', 'report_page.cpp', 'video.cpp']
report_deps = [sim_dep, behaviors_dep]
if ros_enabled
  report_sources += ['bag.cpp', 'belief_markers.cpp']  # osm run --bag, and --hal ros's rviz
  report_deps += ros_dep
endif
report_lib = static_library('osm_report', report_sources,
  include_directories : inc, dependencies : report_deps)
report_dep = declare_dependency(link_with : report_lib, include_directories : inc,
  dependencies : report_deps)
