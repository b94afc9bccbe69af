# OSM as a ROS 1 package (docs/ros.md): the installed share/osm is the package `osm` — its
# package.xml, and in share/osm/ros the launch file, rviz's view and the node's start script.
if ros_enabled
  install_data('package.xml', install_dir : get_option('datadir') / 'osm')
  install_data('trisk.launch', 'trisk.rviz', install_dir : get_option('datadir') / 'osm/ros')
  install_data('sim_node', install_dir : get_option('datadir') / 'osm/ros',
    install_mode : 'rwxr-xr-x')
endif
