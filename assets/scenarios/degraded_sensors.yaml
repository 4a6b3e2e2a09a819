# The default grasp with every sensor degraded and the light changed: a stress-test starting
# point. Only the sensors: section differs from default_grasp.yaml; each key is documented in
# docs/sensors.md (F/T ageing, GelSight degradation, camera light level, colour temperature,
# glare, depth dropout, scene lights). Run: twin run assets/scenarios/degraded_sensors.yaml --dump DIR
name: degraded_sensors
seed: 1
physics:
  rate_hz: 2000
  substeps: auto
  cg_tolerance: 1.0e-4
table:
  friction: 0.6
object:
  name: foam_ball
  shape: sphere
  size_m: [0.065, 0.065, 0.065]
  cell_size_m: 0.013
  position_xy_m: [-0.45, -0.13]
  damage_like: foam_ball
  material:
    youngs_modulus_Pa: 4.0e4
    poisson_ratio: 0.3
    density_kg_m3: 348
    damping_s: 0.01
    friction: 0.8
grasp:
  grasp_force_N: 2.0
  lift_height_m: 0.10
  hold_s: 2.0
  max_slip_m: 0.005
output:
  trace_rate_hz: 100
sensors:
  ft:
    age_years: 3                    # noise, drift and gain loss grow with age
  tactile:
    degradation:
      led_intensity: [0.6, 0.8, 0.5]  # dimmed, unevenly
      gel_sensitivity: 0.8            # a stiffer, worn gel
      worn_patches: 3
      worn_patch_radius_mm: 2.0
      worn_patch_sensitivity: 0.3
      blur_sigma_px: 1.0
      dead_pixel_fraction: 0.001
  camera:
    rgb:
      light_scale: 0.4              # a dim room (0.2 .. 2)
      illuminant_K: 3200            # warm lamps under a daylight white balance
      white_balance_K: 6500
      glare: 1.0
    depth:
      dark_return_hi: 0.12          # more speckled holes on dark surfaces
  lights:                           # one low lamp from the side and a dim warm bulb instead of the key and fill lights
    - {kind: directional, direction: [1.0, -0.3, -0.25], intensity: 1.2}
    - {kind: point, position_m: [-0.2, 0.3, 0.4], intensity: 0.04, colour: [1.0, 0.85, 0.6]}
