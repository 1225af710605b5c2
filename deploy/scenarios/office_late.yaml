# office.yaml with Ant joining 20 minutes late, as an agent that restarts
# would: it starts at home knowing nothing, and hears only the trails sent
# after it started (a best-effort topic keeps no history).
map: ../maps/office.yaml
places:
  - {event: home,   x: 2.0,  y: 2.0,  radius: 1.0}
  - {event: source, x: 26.0, y: 12.0, radius: 1.0}
task: [source, home]
start_event: home
robots:
  - {name: tanis, x: 2.0, y: 2.0, theta: 0.0, start: 0,  drift_deg_per_min: 0.35, wheel_scale: 0.004}
  - {name: bug,   x: 2.0, y: 2.0, theta: 0.0, start: 30, drift_deg_per_min: -1.0, wheel_scale: -0.006}
  - {name: fly,   x: 2.0, y: 2.0, theta: 0.0, start: 60, drift_deg_per_min: 2.0,  wheel_scale: 0.008}
  - {name: ant,   x: 2.0, y: 2.0, theta: 0.0, start: 1200, drift_deg_per_min: 0.8,  wheel_scale: -0.003}
