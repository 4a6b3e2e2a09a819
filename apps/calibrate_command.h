#pragma once
// `twin calibrate {fit, predict, loo, report, bench, replay, squeeze-check}`: object stiffness, damping and damage
// thresholds from real trial logs, and their replay in the Bullet twin (docs/calibration.md).
#include <CLI/CLI.hpp>

/// Registers the `calibrate` subcommand and its sub-subcommands on `app`.
void addCalibrateCommand(CLI::App& app);
