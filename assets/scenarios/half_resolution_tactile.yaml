# The default grasp with both GelSight pads imaged at half resolution: 160 x 120 pixels over the
# same 20.3 x 15.2 mm field (0.1268 mm per pixel), for runs that need cheaper tactile frames. Only
# the sensors: section differs from default_grasp.yaml. In the default grasp the pads' derived
# signals (contact area, force and indentation estimates, centroid, shear) stay close to the full
# resolution's; the README's frame-cost table gives both frames' cost and the differences.
# Run: twin run assets/scenarios/half_resolution_tactile.yaml --dump DIR
name: half_resolution_tactile
seed: 1
physics:
  rate_hz: 2000          # 2 kHz: the F/T sensor's sampling rate
  substeps: auto         # Bullet solver steps per physics step, from the object's stable step
  cg_tolerance: 1.0e-4   # same forces as 1e-5 on this soft ball, 1.7x faster (docs/physics.md)
table:
  friction: 0.6
object:
  name: foam_ball
  shape: sphere
  size_m: [0.065, 0.065, 0.065]   # 65 mm diameter
  cell_size_m: 0.013              # 5 cells across: 216 nodes (odd, so a flat facet rests on the table)
  position_xy_m: [-0.45, -0.13]
  damage_like: foam_ball          # judged by the catalog foam_ball's permanent-set rule (docs/catalog.md)
  material:
    youngs_modulus_Pa: 4.0e4      # soft PU foam ball, tens of kPa (materials-and-damage.md)
    poisson_ratio: 0.3
    density_kg_m3: 348            # 50 g in a 65 mm ball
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
  tactile:
    grid: {width_px: 160, height_px: 120, mm_per_px: 0.1268}
