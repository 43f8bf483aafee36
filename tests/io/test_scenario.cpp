// Scenario files: the automatic driver's keys are read through its parameter table, an absent
// key keeps the qualification's preset.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/diagnostics.hpp"
#include "io/scenario.hpp"

namespace iwdsim::io {
namespace {

TEST(Scenario, DriverKeysComeFromTheDriverTable) {
  const auto dir = std::filesystem::path(IWDSIM_BINARY_DIR) / "test-scratch" / "driver-keys";
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.yaml";
  std::ofstream(file) << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
                      << "route: { constant: { length_m: 100 } }\n"
                      << "driver: { type: auto, qualification: expert, k_mu: 0, v_max_kmh: 60 }\n"
                      << "stop: { time_s: 1 }\n";
  try {
    load_scenario(file, {});
    FAIL() << "k_mu = 0 was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().items().size(), 1u) << e.what();
    EXPECT_NE(std::string(e.what()).find("s.yaml:3: driver.k_mu: found 0; allowed a number in "
                                         "[0.05, 1]"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(file) << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
                      << "route: { constant: { length_m: 100 } }\n"
                      << "driver: { type: auto, qualification: expert, v_max_kmh: 60 }\n"
                      << "stop: { time_s: 1 }\n";
  const Scenario s = load_scenario(file, {});
  EXPECT_EQ(s.driver.auto_params.v_max_kmh, 60.0);
  EXPECT_EQ(s.driver.auto_params.k_mu, driver::auto_driver_preset("expert").k_mu);
}

// A frame of 1e-7 s made a run of minutes take days: solver.frame_s is at least 0.1 ms, and the
// error line names the file, the line, the key and what is allowed.
TEST(Scenario, FrameShorterThanATenthOfAMillisecondIsRefused) {
  const auto dir = std::filesystem::path(IWDSIM_BINARY_DIR) / "test-scratch" / "frame-s";
  std::filesystem::create_directories(dir);
  const auto file = dir / "s.yaml";
  std::ofstream(file) << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
                      << "route: { constant: { length_m: 100 } }\n"
                      << "driver: { type: open_loop, h: [[0, 1]] }\n"
                      << "solver: { frame_s: 1.0e-7 }\n"
                      << "stop: { distance_m: 100 }\n";
  try {
    load_scenario(file, {});
    FAIL() << "frame_s = 1e-7 was accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().items().size(), 1u) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string() +
                                         ":4: solver.frame_s: found 1.0e-7; allowed a number in "
                                         "[0.0001, 1]"),
              std::string::npos)
        << e.what();
  }
  std::ofstream(file) << "vehicle: " << IWDSIM_SOURCE_DIR << "/vehicles/paper-8x8.yaml\n"
                      << "route: { constant: { length_m: 100 } }\n"
                      << "driver: { type: open_loop, h: [[0, 1]] }\n"
                      << "solver: { frame_s: 1.0e-4 }\n"
                      << "output: { rate_hz: 0 }\n"
                      << "stop: { distance_m: 100 }\n";
  EXPECT_EQ(load_scenario(file, {}).solver.frame_s, 1e-4);  // the bound itself is allowed
}

}  // namespace
}  // namespace iwdsim::io
