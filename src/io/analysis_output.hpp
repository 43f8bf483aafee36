// Writes the duty analysis into summary.json (keys of docs/interface.md plus `analysis`,
// `vehicle`, …) and requirements.csv (one row per unit and window), atomically (docs/report.md
// §2).
#pragma once

#include "io/csv.hpp"  // write_file_atomic

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/duty.hpp"
#include "io/number_format.hpp"  // significant

namespace iwdsim::io {

/// The motor object of summary.json `motors.<name>` (units in key names).
nlohmann::json unit_to_json(const analysis::UnitResults& u);

/// The whole analysis: motors, axles, histograms, running average, cooling, energy, envelope.
nlohmann::json to_json(const analysis::Results& r, const analysis::Config& c);

/// Adds the duty analysis to a summary object: sets `motors`, `vehicle`, `analysis`,
/// `running_average`, `requirements`, the frame-sampled energies and shares under `energy` and
/// the cooling figures under `coolant` (the run's own keys there are summary_json's).
void add_analysis(nlohmann::json& summary, const analysis::Results& r, const analysis::Config& c);

/// requirements.csv as text: header `unit,kind,window_label,window_s,window_full,rms_torque_nm,
/// mean_loss_w,t_end_s`; for every motor (kind `motor`) and axle (kind `axle`) one `peak` row
/// (window 0: max |T| and max P_loss, the limit of a vanishing window), one row per moving
/// window (maximum over the run of the window's RMS torque and mean loss) and one `run` row
/// (whole-run RMS and mean). Rows whose window never filled have window_full = 0.
std::string requirements_csv(const analysis::Results& r, const analysis::Config& c);

/// Writes requirements_csv() to `path` atomically.
void write_requirements_csv(const std::filesystem::path& path, const analysis::Results& r,
                            const analysis::Config& c);

}  // namespace iwdsim::io
