# Flight-track baseline and the tracker's end-to-end loop (docs/diagnose.md, kind flow_tracks): 30 ice-like
# spheres (0.5 mm diameter, 917 kg/m³) launched at 0.8–4 m/s, −20…60° in the plane y = 0, in vacuum,
# Earth gravity, nothing to hit. A side camera films them at 2 000 frames/s (640 × 480, 40 mm tall at
# y = 0: 0.083 mm/px, a sphere is 6 px across) for `sandbox track`. The launch states were drawn once
# (seeded) and kept only if no two flights come closer than 2 mm in the first 30 ms, so the spheres
# never touch and their images never merge. flow_launch_air.yaml is the same scene in still air.
# E is lowered to 10 MPa (nothing touches, so it only sets the time step of the run).
name: flow_launch
contact_model: hertz_mindlin_epsd2
gravity: [0, 0, -9.81]
time:
  dt: 5.0e-7
  duration: 0.025
materials:
  ice: {youngs_modulus: 1.0e7, poisson_ratio: 0.33, density: 917}
interactions:
  - pair: [ice, ice]
    restitution: 0.5
    friction: 0.3
    rolling_friction: 0.01
particles:
  - list:
      material: ice
      spheres:
        - {position: [-0.021, 0, 0.0017], velocity: [1.571, 0, 0.684], radius: 2.5e-4}
        - {position: [-0.016, 0, -0.0018], velocity: [1.778, 0, -0.039], radius: 2.5e-4}
        - {position: [-0.0189, 0, -0.0101], velocity: [3.336, 0, 1.091], radius: 2.5e-4}
        - {position: [-0.0198, 0, 0.0053], velocity: [1.889, 0, 2.207], radius: 2.5e-4}
        - {position: [-0.0183, 0, 0.0099], velocity: [2.016, 0, 2.429], radius: 2.5e-4}
        - {position: [-0.0204, 0, 0.0103], velocity: [1.57, 0, 1.52], radius: 2.5e-4}
        - {position: [-0.0229, 0, -0.0084], velocity: [3.554, 0, -0.769], radius: 2.5e-4}
        - {position: [-0.019, 0, -0.0062], velocity: [3.766, 0, 1.001], radius: 2.5e-4}
        - {position: [-0.0192, 0, -0.0132], velocity: [1.873, 0, -0.462], radius: 2.5e-4}
        - {position: [-0.0203, 0, -0.0005], velocity: [3.631, 0, 0.655], radius: 2.5e-4}
        - {position: [-0.0238, 0, -0.0124], velocity: [2.424, 0, 1.966], radius: 2.5e-4}
        - {position: [-0.0211, 0, -0.0059], velocity: [2.765, 0, 0.271], radius: 2.5e-4}
        - {position: [-0.0181, 0, 0.0007], velocity: [2.819, 0, 1.859], radius: 2.5e-4}
        - {position: [-0.0229, 0, 0.0118], velocity: [1.463, 0, 1.314], radius: 2.5e-4}
        - {position: [-0.0239, 0, -0.0053], velocity: [2.271, 0, 1.534], radius: 2.5e-4}
        - {position: [-0.0231, 0, 0.0091], velocity: [1.526, 0, 1], radius: 2.5e-4}
        - {position: [-0.0165, 0, -0.0043], velocity: [3.641, 0, -0.79], radius: 2.5e-4}
        - {position: [-0.0237, 0, -0.001], velocity: [1.461, 0, 0.601], radius: 2.5e-4}
        - {position: [-0.017, 0, 0.0117], velocity: [2.984, 0, 2.341], radius: 2.5e-4}
        - {position: [-0.016, 0, 0.0099], velocity: [3.241, 0, 0.722], radius: 2.5e-4}
        - {position: [-0.0167, 0, 0.007], velocity: [2.389, 0, 1.613], radius: 2.5e-4}
        - {position: [-0.0212, 0, -0.0138], velocity: [1.195, 0, -0.383], radius: 2.5e-4}
        - {position: [-0.0209, 0, 0.0081], velocity: [1.047, 0, 0.379], radius: 2.5e-4}
        - {position: [-0.024, 0, 0.0044], velocity: [0.985, 0, 0.318], radius: 2.5e-4}
        - {position: [-0.0226, 0, 0.0067], velocity: [0.876, 0, 1.019], radius: 2.5e-4}
        - {position: [-0.0172, 0, -0.0121], velocity: [3.349, 0, 0.226], radius: 2.5e-4}
        - {position: [-0.0179, 0, 0.0039], velocity: [1.401, 0, 1.682], radius: 2.5e-4}
        - {position: [-0.0206, 0, -0.0037], velocity: [2.122, 0, 2.242], radius: 2.5e-4}
        - {position: [-0.0212, 0, 0.0037], velocity: [0.794, 0, 0.79], radius: 2.5e-4}
        - {position: [-0.0188, 0, 0.0076], velocity: [1.884, 0, 2.289], radius: 2.5e-4}
output:
  vtk_interval: 0
  plots: false
  frame_states: false
cameras:
  - name: side
    position: [0, -0.25, 0]
    look_at: [0, 0, 0]
    up: [0, 0, 1]
    vertical_fov_deg: 9.148    # 2 atan(20 mm / 250 mm): 40 mm tall at y = 0
    resolution: [640, 480]
    fps: 2000
    color_by: fixed
    color: [0.86, 0.86, 0.86]
    background: [0.12, 0.12, 0.12]
    colorbar: false
    timestamp: false
