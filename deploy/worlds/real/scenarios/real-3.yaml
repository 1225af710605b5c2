# A real building (deploy/worlds/real/LICENSES.md): AWS RoboMaker small warehouse, corner to corner across the hall, legs 22.7 22.7 m
# by the shortest path for a robot of radius 0.35 m. Places and start heading: deploy/worlds/real/LICENSES.md.
map: ../maps/aws-small-warehouse.yaml
places:
  - {event: home, x: 2.98, y: 2.18, radius: 1.0}
  - {event: source, x: 20.98, y: 12.73, radius: 1.0}
task: [source, home]
start_event: home
robots:
  - {name: tanis, x: 2.98, y: 2.18, theta: 0.9828, start: 0, drift_deg_per_min: 0.35, wheel_scale: 0.004}
  - {name: bug, x: 2.98, y: 2.18, theta: 0.9828, start: 30, drift_deg_per_min: -1, wheel_scale: -0.006}
  - {name: fly, x: 2.98, y: 2.18, theta: 0.9828, start: 60, drift_deg_per_min: 2, wheel_scale: 0.008}
  - {name: ant, x: 2.98, y: 2.18, theta: 0.9828, start: 90, drift_deg_per_min: 0.8, wheel_scale: -0.003}
