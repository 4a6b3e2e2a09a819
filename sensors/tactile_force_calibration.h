#pragma once
// The pipeline's force constant k (N/mm^3: force = k x the image's indented volume) for a pad
// whose gel is elastic (gel.contact_model elastic_layer or half_space). There the force is not
// E / t times the volume, as on the thin layer, so k is fitted the way a GelSight is calibrated:
// presses of a known indenter under known loads, on the healthy pad.
#include "sensors/gelsight_model.h"

namespace twin {

/// k fitted by calibrateNormalForce to a 10 mm sphere pressed at the field's centre under 0.2,
/// 0.5, 1.0 and 1.5 N on a pad with these grid, gel and optics (no degradation: a sensor is
/// calibrated healthy; what it loses later is the degradation's to show). Noise from a fixed
/// stream, so the same parameters give the same k. Costs four elastic frames (about 0.1 s).
double fitElasticNormalForceK(const GelSightParams& params);

}  // namespace twin
