# A real building (deploy/worlds/real/LICENSES.md): Willow Garage office, home in the north-west offices, source in the east wing, legs 68.4 68.4 m
# by the shortest path for a robot of radius 0.35 m. Places and start heading: deploy/worlds/real/LICENSES.md.
map: ../maps/willow.yaml
places:
  - {event: home, x: 6.95, y: 45.55, radius: 1.0}
  - {event: source, x: 43.45, y: 30.35, radius: 1.0}
task: [source, home]
start_event: home
robots:
  - {name: tanis, x: 6.95, y: 45.55, theta: 0.2606, start: 0, drift_deg_per_min: 0.35, wheel_scale: 0.004}
  - {name: bug, x: 6.95, y: 45.55, theta: 0.2606, start: 30, drift_deg_per_min: -1, wheel_scale: -0.006}
  - {name: fly, x: 6.95, y: 45.55, theta: 0.2606, start: 60, drift_deg_per_min: 2, wheel_scale: 0.008}
  - {name: ant, x: 6.95, y: 45.55, theta: 0.2606, start: 90, drift_deg_per_min: 0.8, wheel_scale: -0.003}
