# Willow Garage, Menlo Park: the SLAM map of ROS's Stage world, 540 x 587 px at
# 0.1 m (54.0 x 58.7 m). Source and licence: deploy/worlds/real/LICENSES.md.
# free_thresh 0.1: the map's unknown grey (206, occupancy 0.19) is unknown,
# a wall to the simulator, not free floor.
image: willow.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.1
