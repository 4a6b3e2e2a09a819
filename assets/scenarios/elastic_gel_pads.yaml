# The default grasp with both GelSight pads' gel modelled as an elastic layer of its thickness
# (4 mm) bonded to the rigid backing, instead of the default thin layer that takes the object's
# shape and nothing around it (docs/sensors.md, "Gel contact models"). Only the sensors: section
# differs from default_grasp.yaml. The layer's imprint is a contact solve per frame: about 121 ms
# for both pads in this grasp against about 4 for the thin layer; `contact_cell_px: 4` makes it
# about 22 ms, with the pads' signals close to these (docs/sensors.md). Its pipeline needs its own
# force calibration: k below is the one an elastic pad fits itself to known loads on a 10 mm
# sphere when none is given (0.0939, printed by tests/sensors/test_gelsight_elastic.cpp,
# SelfCalibratedPipelineReadsAnotherSpheresLoad), where the thin layer's E / t (0.05 N/mm^3)
# would read about half the load.
# Run: twin run assets/scenarios/elastic_gel_pads.yaml --dump DIR
name: elastic_gel_pads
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
    gel: {contact_model: elastic_layer}
    # The k of the calibration presses (docs/sensors.md, "Gel contact models"); left out, the pad
    # fits it itself at start-up (0.0939). Kept so that this scenario's documented runs stand.
    pipeline: {normal_force_k_N_per_mm3: 0.094}
