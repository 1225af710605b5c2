# AWS RoboMaker small warehouse: a SLAM map (map_saver), 640 x 384 px at
# 0.05 m (32.0 x 19.2 m). Source and licence: deploy/worlds/real/LICENSES.md.
image: aws-small-warehouse.pgm
resolution: 0.05
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
