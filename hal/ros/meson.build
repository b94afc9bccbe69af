# The HAL over ROS 1 (Debian's roscpp and message packages), a feature option
# (-Dros=auto|enabled|disabled); tools/setup.sh installs them, so it is on by default.
ros_names = ['roscpp', 'std_msgs', 'sensor_msgs', 'geometry_msgs', 'trajectory_msgs',
  'tf2_msgs', 'rosgraph_msgs', 'visualization_msgs', 'roslz4']
ros_deps = []
foreach name : ros_names
  ros_deps += dependency(name, required : get_option('ros'), include_type : 'system')
endforeach
# The bag writer (bag.cpp) needs rosbag_storage, whose pkg-config file in Debian 12 requires a
# `pluginlib` that Debian ships as ROS 2's, without one: the library and the header folders of
# pluginlib's chain (class_loader, rcpputils, rcutils, ament_index_cpp) are given here.
ros_bag_libs = ['rosbag_storage', 'class_loader', 'console_bridge', 'boost_filesystem']
foreach name : ros_bag_libs
  ros_deps += cxx.find_library(name, required : get_option('ros'))
endforeach
ros_bag_include = []
foreach folder : ['pluginlib', 'class_loader', 'rcpputils', 'rcutils', 'ament_index_cpp']
  ros_bag_include += '-isystem/usr/include/' + folder
endforeach
ros_enabled = true
foreach d : ros_deps
  ros_enabled = ros_enabled and d.found()
endforeach
if ros_enabled
  # ROS's generated message headers need C++17; only the bridge sees them.
  ros_bridge_lib = static_library('osm_ros_bridge',
    'bag.cpp',
    'belief_publisher.cpp',
    'bridge.cpp',
    'hardware_end.cpp',
    'robot_end.cpp',
    'topics.cpp',
    'wire.cpp',
    include_directories : inc,
    dependencies : ros_deps + [eigen, opencv, dependency('yaml-cpp', include_type : 'system')],
    cpp_args : ros_bag_include,
    override_options : ['cpp_std=c++17'],
    install : true)
  ros_lib = static_library('osm_ros',
    'ros_body.cpp',
    include_directories : inc,
    dependencies : [hal_dep],
    install : true)
  ros_dep = declare_dependency(link_with : [ros_lib, ros_bridge_lib],
    include_directories : inc, dependencies : [hal_dep] + ros_deps,
    compile_args : '-DOSM_ROS=1')
  install_headers('bag.hpp', 'bridge.hpp', 'ros_body.hpp', 'schema_marker.hpp', 'topics.hpp',
    subdir : 'osm/hal/ros')
  install_data('topics.yaml', install_dir : get_option('datadir') / 'osm/hal/ros')
else
  ros_dep = declare_dependency()
endif
