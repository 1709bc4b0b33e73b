# flow_launch.yaml in still air at 20 °C (Schiller–Naumann drag, sandbox/engine/fluid_drag.h): for a 0.5 mm ice
# sphere at 2 m/s the drag is about its weight, so the flights bend visibly within the 25 ms filmed.
extends: flow_launch.yaml
set:
  name: flow_launch_air
  fluid: {density: 1.204, viscosity: 1.81e-5}
