# The bad-input corpus: one case per list item, each its own ctest test
# (Corpus/Corpus.Case/NAME, tests/cli/test_bad_input_corpus.cpp). The format is described in
# README.md beside this file. In short: a case writes `files` into a scratch folder that already
# holds copies of the repo's vehicles/, roads/, scenarios/, inputs/ and of files/ (as corpus/),
# runs `iwdsim check CHECK` and `iwdsim run RUN -o OUT` there (or `iwdsim COMMAND`), and expects
# `status` from each, the `expect` substrings in stderr and, for a refusal, no change at all in
# the scratch folder.
defaults:
  run: corpus/truck.yaml          # the 4x4 truck, open loop, constant road, 1 s

cases:

# ---------------------------------------------------------------------------------------------
# vehicle files (vehicles/*.yaml): the truck's file with one key changed

- name: vehicle_mass_negative
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["mass_kg: 12000", "mass_kg: -5"]] }]
  expect: ["truck-4x4.yaml:4: vehicle.mass_kg: found -5; allowed a number in [100, 1e+06]"]

- name: vehicle_mass_text
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["mass_kg: 12000", "mass_kg: heavy"]] }]
  expect: ["truck-4x4.yaml:4: vehicle.mass_kg: found 'heavy'; allowed a number in [100, 1e+06]"]

- name: vehicle_gear_ratio_negative
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["ratio: 12", "ratio: -12"]] }]
  expect: ["truck-4x4.yaml:20: vehicle.gear.ratio: found -12"]

- name: vehicle_unknown_key
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["mass_kg: 12000\n", "mass_kg: 12000\nmass_kgs: 3\n"]] }]
  expect: ["truck-4x4.yaml:5: vehicle.mass_kgs: found unknown key"]

- name: vehicle_missing_required_key
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["mass_kg: 12000\n", ""]] }]
  expect: ["truck-4x4.yaml", "vehicle.mass_kg: found no value (missing key)"]

- name: vehicle_track_is_a_list
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["{ x_from_rear_m: 4.0, track_m: 2.0,", "{ x_from_rear_m: 4.0, track_m: [2.0],"]] }]
  expect: ["truck-4x4.yaml:10: vehicle.axles[0].track_m: found a list"]

- name: vehicle_slip_curve_unknown
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["  patch_length_m: 0.3\n", "  patch_length_m: 0.3\n  slip_curve: linear\n"]] }]
  expect: ["truck-4x4.yaml:15: vehicle.tyre.slip_curve: found 'linear'; allowed one of exponential, magic_formula"]

- name: vehicle_malformed_yaml
  class: located
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0"]] }]
  expect: ["truck-4x4.yaml:", "malformed YAML"]

- name: vehicle_empty_file
  class: located
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, text: "" }]
  expect: ["truck-4x4.yaml: found an empty file (no YAML document, or only comments); allowed a vehicle mapping"]

- name: vehicle_comments_only
  class: located
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, text: "# a vehicle, some day\n" }]
  expect: ["truck-4x4.yaml: found an empty file"]

- name: vehicle_is_a_folder
  class: located
  kind: vehicle
  files: [{ path: corpus/truck.yaml, replace: [["vehicle: ../vehicles/truck-4x4.yaml", "vehicle: ../vehicles"]] }]
  expect: ["vehicles: found a folder, not a regular file"]

- name: vehicle_empty_path
  class: located
  kind: vehicle
  files: [{ path: corpus/truck.yaml, replace: [["vehicle: ../vehicles/truck-4x4.yaml", "vehicle: ''"]] }]
  expect: ["corpus/truck.yaml:2: vehicle: found '' (an empty path)"]

- name: vehicle_missing_file
  class: located
  kind: vehicle
  files: [{ path: corpus/truck.yaml, replace: [["vehicle: ../vehicles/truck-4x4.yaml", "vehicle: nowhere.yaml"]] }]
  expect: ["nowhere.yaml: found no readable file; allowed a path to an existing YAML file"]

- name: vehicle_duplicate_key
  class: duplicates
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["cg_height_m: 1.2\n", "cg_height_m: 1.2\nmass_kg: 9\n"]] }]
  expect: ["truck-4x4.yaml:8: mass_kg: found 'mass_kg' a second time (first at line 4); allowed each key once in a mapping"]

- name: vehicle_duplicate_nested_key
  class: duplicates
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["  max_speed_rpm: 5000\n", "  max_speed_rpm: 5000\n  max_torque_nm: 900\n"]] }]
  expect: ["truck-4x4.yaml:19: motor.max_torque_nm: found 'max_torque_nm' a second time (first at line 16)"]

- name: vehicle_duplicate_key_in_flow_mapping
  class: duplicates
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["driven: true }", "driven: true, track_m: 2.1 }"]] }]
  expect: ["truck-4x4.yaml:10: axles[0].track_m: found 'track_m' a second time (first at line 10)"]

- name: vehicle_second_document
  class: duplicates
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, append: "---\nmass_kg: 1\n" }]
  expect: ["truck-4x4.yaml:25: found a second YAML document (the first starts at line 3); allowed one document per file"]

- name: vehicle_dev_zero
  class: limits
  kind: vehicle
  files: [{ path: corpus/truck.yaml, replace: [["vehicle: ../vehicles/truck-4x4.yaml", "vehicle: /dev/zero"]] }]
  expect: ["/dev/zero: found a character device, not a regular file"]

- name: vehicle_link_to_dev_zero
  class: limits
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, symlink: /dev/zero }]
  expect: ["truck-4x4.yaml: found a character device, not a regular file"]

- name: vehicle_fifo
  class: limits
  kind: vehicle
  note: a fifo would block the reader that opened it; it is refused without being opened
  files: [{ path: vehicles/truck-4x4.yaml, fifo: true }]
  expect: ["truck-4x4.yaml: found a fifo (named pipe), not a regular file"]

- name: vehicle_over_4_mib
  class: limits
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, repeat: "# ballast ballast ballast ballast ballast\n", times: 110000 }]
  expect: ["truck-4x4.yaml: found a file of", "allowed a YAML file of at most 4 MiB"]

- name: vehicle_nested_too_deep
  class: limits
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, append: "deep: [[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]]\n" }]
  expect: ["truck-4x4.yaml:25: found lists or mappings nested 65 deep", "allowed nesting at most 64 deep"]

- name: vehicle_too_many_nodes
  class: limits
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, append: "ballast:\n", repeat: "  - 1\n", times: 200001 }]
  expect: ["truck-4x4.yaml:", "found more than 200000 YAML nodes", "allowed at most 200000 nodes"]

- name: vehicle_too_heavy_to_move_ends_with_no_progress
  class: limits
  kind: vehicle
  note: motors of 1 N·m creep (0.3 m in 120 s) against the rolling resistance; the run ends at 120 s, not at the 1000 s default limit
  files:
    - { path: vehicles/truck-4x4.yaml, replace: [["max_torque_nm: 800", "max_torque_nm: 1"], ["max_power_kw: 60", "max_power_kw: 0.001"]] }
    - { path: corpus/truck.yaml, replace: [["stop: { time_s: 1 }", "stop: { distance_m: 100 }\nsolver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }"]] }
  status: 0
  stop_reason: no progress

- name: vehicle_too_weak_for_the_grade_rolls_back
  class: backward
  kind: vehicle
  note: 80 N·m motors at full throttle cannot hold the truck on a 30 % grade
  files:
    - { path: vehicles/truck-4x4.yaml, replace: [["max_torque_nm: 800", "max_torque_nm: 80"], ["max_power_kw: 60", "max_power_kw: 6"]] }
    - { path: corpus/truck.yaml, replace: [["{ length_m: 500 }", "{ length_m: 500, grade: 0.3 }"], ["h: [[0, 0.5]]", "h: [[0, 1]]"], ["stop: { time_s: 1 }", "stop: { distance_m: 100 }"]] }
  status: 0
  stop_reason: rolled back

# ---------------------------------------------------------------------------------------------
# road files (roads/*.yaml): corpus/road.yaml generates its route from roads/soil-compacted.yaml
# of the scratch folder (IWDSIM_DATA_DIR)

- name: road_sigma_negative
  class: range
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["sigma_k_per_m: 0.0115", "sigma_k_per_m: -1"]] }]
  expect: ["roads/soil-compacted.yaml:21: curvature.sigma_k_per_m: found -1; allowed a number in [0, 1]"]

- name: road_mu_text
  class: range
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["mu_min: 0.31", "mu_min: low"]] }]
  expect: ["roads/soil-compacted.yaml:30: friction.mu_min: found 'low'"]

- name: road_harmonics_fraction
  class: range
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["harmonics: 64", "harmonics: 64.5"]] }]
  expect: ["roads/soil-compacted.yaml:8: harmonics: found '64.5'; allowed a whole number in [4, 1024]"]

- name: road_harmonics_huge
  class: range
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["harmonics: 64", "harmonics: 1000000"]] }]
  expect: ["roads/soil-compacted.yaml:8: harmonics: found '1000000'; allowed a whole number in [4, 1024]"]

- name: road_unknown_key
  class: range
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["surface: soil ", "colour: brown\nsurface: soil "]] }]
  expect: ["roads/soil-compacted.yaml:7: colour: found unknown key"]

- name: road_inline_mapping_missing_keys
  class: range
  kind: road
  files: [{ path: corpus/truck.yaml, replace: [["route: { constant: { length_m: 500 } }", "route: { road: { name: mine, harmonics: 16 }, length_m: 500 }"]] }]
  expect: ["corpus/truck.yaml:3: route.road.curvature: found no value (missing key)"]

- name: road_duplicate_key
  class: duplicates
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["harmonics: 64 ", "harmonics: 64\nharmonics: 32 "]] }]
  expect: ["roads/soil-compacted.yaml:9: harmonics: found 'harmonics' a second time (first at line 8)"]

- name: road_duplicate_nested_key
  class: duplicates
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["  mu_max: 0.85 ", "  mu_max: 0.85\n  mu_min: 0.2 "]] }]
  expect: ["roads/soil-compacted.yaml:32: friction.mu_min: found 'mu_min' a second time (first at line 30)"]

- name: road_second_document
  class: duplicates
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, append: "---\nname: another\n" }]
  expect: ["roads/soil-compacted.yaml:", "found a second YAML document (the first starts at line 4)"]

- name: road_empty_file
  class: located
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, text: "# to be measured\n" }]
  expect: ["roads/soil-compacted.yaml: found an empty file"]

- name: road_unknown_preset
  class: located
  kind: road
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["road: soil-compacted", "road: moon-dust"]] }]
  expect: ["corpus/road.yaml:4: route.road: found unknown preset 'moon-dust'; allowed one of gravel, highway-dry, highway-wet, offroad-track, secondary-paved, soil-compacted"]

- name: road_file_is_a_folder
  class: located
  kind: road
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["road: soil-compacted", "road: ../roads/"]] }]
  expect: ["found a folder, not a regular file"]

- name: road_malformed_yaml
  class: located
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["mu_min: 0.31", "mu_min: [0.31"]] }]
  expect: ["roads/soil-compacted.yaml:", "malformed YAML"]

- name: road_over_4_mib
  class: limits
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, repeat: "# ballast ballast ballast ballast ballast\n", times: 110000 }]
  expect: ["roads/soil-compacted.yaml: found a file of", "at most 4 MiB"]

- name: road_dev_zero
  class: limits
  kind: road
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["road: soil-compacted", "road: /dev/zero"]] }]
  expect: ["/dev/zero: found a character device, not a regular file"]

- name: road_file_of_route_command
  class: range
  kind: road
  note: iwdsim route reads a road file as a scenario does, and writes no CSV when it is refused
  command: route --road-file roads/gravel.yaml --length-m 100 -o r.csv
  files: [{ path: roads/gravel.yaml, replace: [["sigma_grade: 0.03", "sigma_grade: -0.03"]] }]
  expect: ["roads/gravel.yaml:18: grade.sigma_grade: found -0.03; allowed a number in [0, 1]"]

# ---------------------------------------------------------------------------------------------
# scenario files (scenarios/*.yaml, corpus/*.yaml)

- name: scenario_driver_type_unknown
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["type: open_loop", "type: robot"]] }]
  expect: ["corpus/truck.yaml:4: driver.type: found 'robot'; allowed one of auto, open_loop, replay"]

- name: scenario_ambient_too_hot
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "environment: { ambient_c: 70 }\n" }]
  expect: ["corpus/truck.yaml:6: environment.ambient_c: found 70; allowed a number in [-50, 60]"]

- name: scenario_rtol_too_big
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "solver: { rtol: 2 }\n" }]
  expect: ["corpus/truck.yaml:6: solver.rtol: found 2; allowed a number in [1e-10, 0.001]"]

- name: scenario_max_steps_zero
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "solver: { max_steps_per_frame: 0 }\n" }]
  expect: ["corpus/truck.yaml:6: solver.max_steps_per_frame: found '0'; allowed a whole number in [1, 100000000]"]

- name: scenario_rate_not_whole_frames
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "output: { rate_hz: 30 }\n" }]
  expect: ["corpus/truck.yaml:6: output.rate_hz: found 30; allowed a rate whose period is a whole number of frames of 0.01 s"]

- name: scenario_initial_speed_too_high
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "initial: { speed_kmh: 300 }\n" }]
  expect: ["corpus/truck.yaml:6: initial.speed_kmh: found 300; allowed a number in [0, 200]"]

- name: scenario_constant_mu_zero
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["{ length_m: 500 }", "{ length_m: 500, mu: 0 }"]] }]
  expect: ["corpus/truck.yaml:3: route.constant.mu: found 0; allowed a number in (0, 2]"]

- name: scenario_no_stop_condition
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["stop: { time_s: 1 }", "stop: {}"]] }]
  expect: ["corpus/truck.yaml:5: stop: found no stop condition; allowed distance_m, time_s and/or convergence"]

- name: scenario_two_route_kinds
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["{ constant: { length_m: 500 } }", "{ constant: { length_m: 500 }, file: route.csv }"]] }]
  expect: ["corpus/truck.yaml:3: route: found more than one route kind; allowed exactly one of constant, file, road"]

- name: scenario_qualification_unknown
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["{ type: open_loop, h: [[0, 0.5]] }", "{ type: auto, qualification: pro }"]] }]
  expect: ["corpus/truck.yaml:4: driver.qualification: found 'pro'; allowed one of novice, average, expert"]

- name: scenario_shipped_route_length_negative
  class: range
  kind: scenario
  run: scenarios/paper-8x8-soil.yaml --set stop.distance_m=5
  files: [{ path: scenarios/paper-8x8-soil.yaml, replace: [["length_m: 2000", "length_m: -2000"]] }]
  expect: ["scenarios/paper-8x8-soil.yaml:4: route.length_m: found -2000; allowed a number in (0, 1e+07]"]

- name: scenario_frame_below_a_tenth_of_a_millisecond
  class: limits
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "solver: { frame_s: 5.0e-5 }\n" }]
  expect: ["corpus/truck.yaml:6: solver.frame_s: found 5.0e-5; allowed a number in [0.0001, 1]"]

- name: scenario_is_a_folder
  class: located
  kind: scenario
  run: corpus
  expect: ["corpus: found a folder, not a regular file"]

- name: scenario_dev_zero
  class: limits
  kind: scenario
  run: /dev/zero
  expect: ["/dev/zero: found a character device, not a regular file"]

- name: scenario_over_4_mib
  class: limits
  kind: scenario
  files: [{ path: corpus/truck.yaml, repeat: "# ballast ballast ballast ballast ballast\n", times: 110000 }]
  expect: ["corpus/truck.yaml: found a file of", "at most 4 MiB"]

- name: scenario_alias_bomb
  class: limits
  kind: scenario
  note: ten levels of ten aliases stand for 10^10 nodes
  files:
    - path: corpus/truck.yaml
      append: |
        x0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
        x1: &a1 [*a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0, *a0]
        x2: &a2 [*a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1, *a1]
        x3: &a3 [*a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2, *a2]
        x4: &a4 [*a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3, *a3]
        x5: &a5 [*a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4, *a4]
        x6: &a6 [*a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5, *a5]
        x7: &a7 [*a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6, *a6]
        x8: &a8 [*a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7, *a7]
        x9: &a9 [*a8, *a8, *a8, *a8, *a8, *a8, *a8, *a8, *a8, *a8]
  expect: ["corpus/truck.yaml:", "found more than 200000 YAML nodes"]

- name: scenario_standing_vehicle_ends_with_no_progress
  class: limits
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]]", "h: [[0, 0]]"], ["stop: { time_s: 1 }", "stop: { distance_m: 1000 }\nsolver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }"]] }]
  status: 0
  stop_reason: no progress

- name: scenario_convergence_without_motion_ends
  class: limits
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]]", "h: [[0, 0]]"], ["stop: { time_s: 1 }", "stop: { convergence: { window_m: 100, tolerance_kmh: 0.5, min_distance_m: 0 } }\nsolver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }"]] }]
  status: 0
  stop_reason: no progress

- name: scenario_crawl_ends_at_the_default_time_limit
  class: limits
  kind: scenario
  note: a crawl of 0.05 m/s gains more than 1 m per 120 s but not 60 m in max(600, 10 x 60) s
  files:
    - { path: corpus/truck.yaml, replace: [["h: [[0, 0.5]]", "h: [[0, 0.01676]]"], ["stop: { time_s: 1 }", "stop: { distance_m: 60 }\nsolver: { frame_s: 0.1 }\noutput: { rate_hz: 0 }"]] }
    - { path: vehicles/truck-4x4.yaml, replace: [["cda_m2: 5.0", "cda_m2: 0"]] }
  status: 0
  stop_reason: default time limit reached

- name: scenario_grade_rolls_back
  class: backward
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["{ length_m: 500 }", "{ length_m: 500, grade: 0.3, f: 0 }"], ["h: [[0, 0.5]]", "h: [[0, 0]]"], ["stop: { time_s: 1 }", "stop: { distance_m: 100 }"]] }]
  status: 0
  stop_reason: rolled back

- name: scenario_grade_too_steep_to_hold_rolls_back
  class: backward
  kind: scenario
  note: up the grade at 30 km/h with the motors idle, then 5 m back below the furthest point
  files: [{ path: corpus/truck.yaml, replace: [["{ length_m: 500 }", "{ length_m: 500, grade: 0.3 }"], ["h: [[0, 0.5]]", "h: [[0, 0]]"], ["stop: { time_s: 1 }", "stop: { distance_m: 100 }\ninitial: { speed_kmh: 30 }"]] }]
  status: 0
  stop_reason: rolled back

- name: scenario_open_loop_h_out_of_range
  class: replay
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]]", "h: [[0, 0.5], [1, 50]]"]] }]
  expect: ["corpus/truck.yaml:4: driver.h[1][1]: found 50 (at t_s 1); allowed a number in [-1, 1]"]

- name: scenario_open_loop_brake_negative
  class: replay
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]] }", "h: [[0, 0.5]],\n  brake: [[0, -3]] }"]] }]
  expect: ["corpus/truck.yaml:5: driver.brake[0][1]: found -3 (at t_s 0); allowed a number in [0, 1]"]

- name: scenario_open_loop_steering_huge
  class: replay
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]] }", "h: [[0, 0.5]], steer_wheel_rad: [[0, 1.0e6]] }"]] }]
  expect: ["corpus/truck.yaml:4: driver.steer_wheel_rad[0][1]: found 1e+06 (at t_s 0); allowed a number in [-20, 20]"]

- name: scenario_open_loop_time_backwards
  class: replay
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]]", "h: [[1, 0], [0.5, 0]]"]] }]
  expect: ["corpus/truck.yaml:4: driver.h[1][0]: found 0.5 after 1 (out of time order)"]

- name: scenario_open_loop_row_of_three
  class: replay
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]]", "h: [[0, 0.5, 1]]"]] }]
  expect: ["corpus/truck.yaml:4: driver.h"]

- name: scenario_duplicate_stop
  class: duplicates
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "stop: { distance_m: 5 }\n" }]
  expect: ["corpus/truck.yaml:6: stop: found 'stop' a second time (first at line 5); allowed each key once in a mapping"]

- name: scenario_duplicate_key_in_flow_mapping
  class: duplicates
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["{ type: open_loop,", "{ type: open_loop, type: auto,"]] }]
  expect: ["corpus/truck.yaml:4: driver.type: found 'type' a second time (first at line 4)"]

- name: scenario_second_document
  class: duplicates
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "---\nstop: { time_s: 2 }\n" }]
  expect: ["corpus/truck.yaml:6: found a second YAML document (the first starts at line 2); allowed one document per file"]

- name: scenario_shipped_second_document
  class: duplicates
  kind: scenario
  run: scenarios/demo-8x8-open-loop.yaml --set stop.time_s=1
  files: [{ path: scenarios/demo-8x8-open-loop.yaml, append: "---\n" }]
  expect: ["scenarios/demo-8x8-open-loop.yaml:", "found a second YAML document"]

- name: scenario_empty_file
  class: located
  kind: scenario
  files: [{ path: corpus/truck.yaml, text: "" }]
  same_errors: false
  expect: ["corpus/truck.yaml: found an empty file (no YAML document, or only comments)"]

- name: scenario_comments_only
  class: located
  kind: scenario
  files: [{ path: corpus/truck.yaml, text: "# vehicle: ../vehicles/truck-4x4.yaml\n" }]
  same_errors: false
  expect: ["corpus/truck.yaml: found an empty file"]

- name: scenario_missing_file
  class: located
  kind: scenario
  run: corpus/nowhere.yaml
  expect: ["corpus/nowhere.yaml: found no readable file; allowed a path to an existing YAML file"]

- name: scenario_malformed_yaml
  class: located
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["h: [[0, 0.5]] }", "h: [[0, 0.5] }"]] }]
  expect: ["corpus/truck.yaml:", "malformed YAML"]

- name: scenario_seed_negative
  class: seed
  kind: scenario
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["seed: 1", "seed: -1"]] }]
  expect: ["corpus/road.yaml:4: route.seed: found '-1'; allowed a whole number in [0, 2147483647]"]

- name: scenario_seed_above_int32
  class: seed
  kind: scenario
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["seed: 1", "seed: 2147483648"]] }]
  expect: ["corpus/road.yaml:4: route.seed: found '2147483648'; allowed a whole number in [0, 2147483647]"]

- name: scenario_seed_two_to_the_64
  class: seed
  kind: scenario
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["seed: 1", "seed: 18446744073709551616"]] }]
  expect: ["corpus/road.yaml:4: route.seed: found '18446744073709551616'", "allowed a whole number in [0, 2147483647]"]

- name: scenario_seed_fraction
  class: seed
  kind: scenario
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["seed: 1", "seed: 1.5"]] }]
  expect: ["corpus/road.yaml:4: route.seed: found '1.5'; allowed a whole number in [0, 2147483647]"]

- name: scenario_seed_text
  class: seed
  kind: scenario
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["seed: 1", "seed: lucky"]] }]
  expect: ["corpus/road.yaml:4: route.seed: found 'lucky'"]

# ---------------------------------------------------------------------------------------------
# route CSV (route: { file: ... }): corpus/route.yaml drives along corpus/route.csv

- name: route_mu_text
  class: range
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "600,0,0,abc,0.015\n" }]
  expect: ["corpus/route.csv:6: mu: found 'abc'; allowed a finite number"]

- name: route_mu_negative
  class: range
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "600,0,0,-0.2,0.015\n" }]
  expect: ["corpus/route.csv:6: mu: found -0.2; allowed a number in (0, 2]"]

- name: route_f_too_big
  class: range
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "600,0,0,0.8,1.5\n" }]
  expect: ["corpus/route.csv:6: f: found 1.5; allowed a number in [0, 1)"]

- name: route_grade_vertical
  class: range
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "600,0,1,0.8,0.015\n" }]
  expect: ["corpus/route.csv:6: grade: found 1; allowed a number in (-1, 1)"]

- name: route_s_not_increasing
  class: range
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "50,0,0,0.8,0.015\n" }]
  expect: ["corpus/route.csv:6: s_m: found 50 after 500; allowed strictly increasing s_m"]

- name: route_missing_column
  class: range
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, replace: [["s_m,curvature_per_m,grade,mu,f", "s_m,curvature_per_m,grade,mu,friction"]] }]
  expect: ["corpus/route.csv:1: f: found no column 'f'; allowed a header with s_m,curvature_per_m,grade,mu,f"]

- name: route_nan
  class: range
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "600,nan,0,0.8,0.015\n" }]
  expect: ["corpus/route.csv:6: curvature_per_m: found 'nan'; allowed a finite number"]

- name: route_one_row
  class: limits
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, text: "s_m,curvature_per_m,grade,mu,f\n0,0,0,0.8,0.015\n" }]
  expect: ["corpus/route.csv: found 1 rows; allowed at least 2 rows"]

- name: route_line_over_1_mib
  class: limits
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "600,0,0,0.8,0.015", repeat: "0", times: 1100000 }]
  expect: ["corpus/route.csv:6: found a line of more than 1048576 bytes"]

- name: route_file_is_a_folder
  class: limits
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.yaml, replace: [["file: route.csv", "file: ."]] }]
  expect: ["found a folder, not a regular file"]

- name: route_dev_zero
  class: limits
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.yaml, replace: [["file: route.csv", "file: /dev/zero"]] }]
  expect: ["/dev/zero: found a character device, not a regular file"]

- name: route_fifo
  class: limits
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, fifo: true }]
  expect: ["corpus/route.csv: found a fifo (named pipe), not a regular file"]

- name: route_empty_path
  class: located
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.yaml, replace: [["file: route.csv", "file: ''"]] }]
  expect: ["corpus/route.yaml:3: route.file: found '' (an empty path)"]

- name: route_missing_file
  class: located
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.yaml, replace: [["file: route.csv", "file: nowhere.csv"]] }]
  expect: ["corpus/nowhere.csv: found no readable file"]

- name: route_empty_file
  class: located
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, text: "" }]
  expect: ["corpus/route.csv"]

- name: route_grade_rolls_back
  class: backward
  kind: route_csv
  run: corpus/route.yaml
  files:
    - { path: corpus/route.csv, text: "s_m,curvature_per_m,grade,mu,f\n0,0,0.3,0.8,0\n500,0,0.3,0.8,0\n" }
    - { path: corpus/route.yaml, replace: [["h: [[0, 0.5]]", "h: [[0, 0]]"], ["stop: { time_s: 1 }", "stop: { distance_m: 100 }"]] }
  status: 0
  stop_reason: rolled back

# ---------------------------------------------------------------------------------------------
# replay CSV (driver: { type: replay, file: ... }): corpus/replay.yaml replays corpus/rec.csv,
# held to the open-loop rules

- name: replay_h_out_of_range
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "1.5,50,0,0\n" }]
  expect: ["corpus/rec.csv:5: h: found 50 (at t_s 1.5); allowed a number in [-1, 1]"]

- name: replay_brake_negative
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "1.5,0.5,0,-3\n" }]
  expect: ["corpus/rec.csv:5: brake: found -3 (at t_s 1.5); allowed a number in [0, 1]"]

- name: replay_brake_above_one
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "1.5,0,0,1.5\n" }]
  expect: ["corpus/rec.csv:5: brake: found 1.5 (at t_s 1.5); allowed a number in [0, 1]"]

- name: replay_steering_huge
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "1.5,0.5,1e300,0\n" }]
  expect: ["corpus/rec.csv:5: steer_wheel_rad: found 1e+300 (at t_s 1.5); allowed a number in [-20, 20]"]

- name: replay_time_backwards
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "0.5,0,0,0\n" }]
  expect: ["corpus/rec.csv:5: t_s: found 0.5 after 1 (out of time order)", "allowed rows in time order"]

- name: replay_h_text
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "1.5,full,0,0\n" }]
  expect: ["corpus/rec.csv:5: h: found 'full'; allowed a finite number"]

- name: replay_time_infinite
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "inf,0,0,0\n" }]
  expect: ["corpus/rec.csv:5: t_s: found 'inf'; allowed a finite number"]

- name: replay_no_h_column
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, replace: [["t_s,h,steer_wheel_rad,brake", "t_s,throttle,steer_wheel_rad,brake"]] }]
  expect: ["corpus/rec.csv:1: found no t_s, h or steer_wheel_rad column; allowed a timeseries.csv written by iwdsim run"]

- name: replay_no_rows
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, text: "t_s,h,steer_wheel_rad,brake\n" }]
  expect: ["corpus/rec.csv: found no rows; allowed a recorded time series with at least one row"]

- name: replay_many_bad_rows_stop_at_twenty
  class: replay
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, repeat: "2,9,0,0\n", times: 30 }]
  expect: ["corpus/rec.csv:24: h: found 9 (at t_s 2)", "corpus/rec.csv:24: found more problems (the first 20 are shown)"]

- name: trace_time_decreasing
  class: range
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "1.5,1,0\n" }]
  expect: ["corpus/trace.csv:5: t_s: found 1.5 s after 2 s (decreasing); allowed strictly increasing times"]

- name: trace_time_repeated
  class: range
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "2,1,0\n" }]
  expect: ["corpus/trace.csv:5: t_s: found 2 s after 2 s (repeated); allowed strictly increasing times"]

- name: trace_speed_negative
  class: range
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "3,-1,0\n" }]
  expect: ["corpus/trace.csv:5: speed_mps: found -1 m/s; allowed a speed >= 0 m/s"]

- name: trace_speed_missing
  class: range
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "3,,0\n" }]
  expect: ["corpus/trace.csv:5: speed_mps: found ''; allowed a finite number"]

- name: trace_one_row
  class: range
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, text: "t_s,speed_mps\n0,0\n" }]
  expect: ["corpus/trace.csv: found 1 row; allowed a trace of at least 2 rows"]

- name: trace_grade_vertical
  class: range
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "3,1,1\n" }]
  expect: ["corpus/trace.csv:5: grade: found 1; allowed a grade (tan α) in (-1, 1)"]

- name: trace_without_file
  class: located
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.yaml, replace: [["type: trace, file: trace.csv", "type: trace"]] }]
  expect: ["corpus/trace.yaml:3: driver.file: found no value (missing key); allowed a path to a speed-trace CSV file"]

- name: trace_unreachable_speed_is_not_an_error
  class: range
  kind: trace_csv
  note: 100 m/s is beyond the truck; the run reports it as time outside the EPA band
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, text: "t_s,speed_mps\n0,0\n2,100\n" }]
  status: 0
  stop_reason: end of trace

- name: replay_file_is_a_folder
  class: limits
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/replay.yaml, replace: [["file: rec.csv", "file: ."]] }]
  expect: ["found a folder, not a regular file"]

- name: replay_dev_zero
  class: limits
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/replay.yaml, replace: [["file: rec.csv", "file: /dev/zero"]] }]
  expect: ["/dev/zero: found a character device, not a regular file"]

- name: replay_line_over_1_mib
  class: limits
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, append: "1.5,0,0,", repeat: "0", times: 1100000 }]
  expect: ["corpus/rec.csv:5: found a line of more than 1048576 bytes"]

- name: replay_empty_path
  class: located
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/replay.yaml, replace: [["file: rec.csv", "file: ''"]] }]
  expect: ["corpus/replay.yaml:4: driver.file: found '' (an empty path)"]

- name: replay_missing_file
  class: located
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/replay.yaml, replace: [["file: rec.csv", "file: nowhere.csv"]] }]
  expect: ["corpus/nowhere.csv: found no readable file"]

- name: replay_empty_file
  class: located
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, text: "" }]
  expect: ["corpus/rec.csv"]

- name: replay_on_a_grade_rolls_back
  class: backward
  kind: replay_csv
  run: corpus/replay.yaml
  files:
    - { path: corpus/rec.csv, text: "t_s,h,steer_wheel_rad,brake\n0,0,0,0\n" }
    - { path: corpus/replay.yaml, replace: [["{ length_m: 500 }", "{ length_m: 500, grade: 0.3, f: 0 }"], ["stop: { time_s: 1 }", "stop: { distance_m: 100 }"]] }
  status: 0
  stop_reason: rolled back

# ---------------------------------------------------------------------------------------------
# motor loss map (motor.loss.map of a vehicle): corpus/loss-map.yaml drives
# corpus/truck-loss-map.yaml, the truck with a 3 x 3 map

- name: loss_map_negative_loss
  class: range
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["[[300, 600, 900]", "[[300, -600, 900]"]] }]
  expect: ["corpus/truck-loss-map.yaml:23: vehicle.motor.loss.map.loss_w: found -600; allowed a number in [0, 1e+07]"]

- name: loss_map_speed_text
  class: range
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["speed_rpm: [0, 2500, 5000]", "speed_rpm: [0, 2500, fast]"]] }]
  expect: ["corpus/truck-loss-map.yaml:22: vehicle.motor.loss.map.speed_rpm[2]: found 'fast'"]

- name: loss_map_torque_not_a_list
  class: range
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["torque_nm: [0, 400, 800]", "torque_nm: 800"]] }]
  expect: ["corpus/truck-loss-map.yaml:21: vehicle.motor.loss.map.torque_nm: found"]

- name: loss_map_too_few_rows
  class: range
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [[", [2000, 3000, 4000]]", "]"]] }]
  expect: ["corpus/truck-loss-map.yaml:23: vehicle.motor.loss.map.loss_w: found a list of 2 items; allowed a list of at least 3 rows [3 numbers]"]

- name: loss_map_short_row
  class: range
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["[800, 1400, 2200]", "[800, 1400]"]] }]
  expect: ["corpus/truck-loss-map.yaml:23: vehicle.motor.loss.map.loss_w"]

- name: loss_map_unknown_key
  class: range
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["      torque_nm:", "      temperature_c: [20]\n      torque_nm:"]] }]
  expect: ["corpus/truck-loss-map.yaml:21: vehicle.motor.loss.map.temperature_c: found unknown key"]

- name: loss_map_one_speed
  class: limits
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["speed_rpm: [0, 2500, 5000]", "speed_rpm: [0]"]] }]
  expect: ["corpus/truck-loss-map.yaml:22: vehicle.motor.loss.map.speed_rpm: found a list of 1 item"]

- name: loss_map_torque_beyond_the_motor
  class: range
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["torque_nm: [0, 400, 800]", "torque_nm: [-800, 0, 800]"]] }]
  expect: ["corpus/truck-loss-map.yaml:21: vehicle.motor.loss.map.torque_nm"]

- name: loss_map_duplicate_key
  class: duplicates
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["      speed_rpm:", "      torque_nm: [0, 800]\n      speed_rpm:"]] }]
  expect: ["corpus/truck-loss-map.yaml:22: motor.loss.map.torque_nm: found 'torque_nm' a second time (first at line 21)"]

- name: loss_map_duplicate_section
  class: duplicates
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["    map:\n", "    map: { torque_nm: [0, 1] }\n    map:\n"]] }]
  expect: ["corpus/truck-loss-map.yaml:21: motor.loss.map: found 'map' a second time (first at line 20)"]

- name: loss_map_second_document
  class: duplicates
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, append: "---\nmotor: { loss: { map: {} } }\n" }]
  expect: ["corpus/truck-loss-map.yaml:30: found a second YAML document (the first starts at line 3)"]

- name: loss_map_malformed_yaml
  class: located
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["[2000, 3000, 4000]]", "[2000, 3000, 4000]"]] }]
  expect: ["corpus/truck-loss-map.yaml:", "malformed YAML"]

- name: loss_map_no_value
  class: located
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/truck-loss-map.yaml, replace: [["    map:\n      torque_nm: [0, 400, 800]\n      speed_rpm: [0, 2500, 5000]\n      loss_w: [[300, 600, 900], [800, 1400, 2200], [2000, 3000, 4000]]\n", "    map:\n"]] }]
  expect: ["corpus/truck-loss-map.yaml:20: vehicle.motor.loss.map"]

- name: loss_map_vehicle_rolls_back
  class: backward
  kind: loss_map
  run: corpus/loss-map.yaml
  files: [{ path: corpus/loss-map.yaml, replace: [["{ length_m: 500 }", "{ length_m: 500, grade: 0.3, f: 0 }"], ["h: [[0, 0.5]]", "h: [[0, 0]]"], ["stop: { time_s: 1 }", "stop: { distance_m: 100 }"]] }]
  status: 0
  stop_reason: rolled back

# ---------------------------------------------------------------------------------------------
# input maps (inputs/*.yaml): read by `iwdsim drive` before its window opens (and, for the map a
# scenario names, by `iwdsim check`); corpus/human.yaml names inputs/generic-wheel.yaml. No
# display is needed: the map is refused first.

- name: input_map_axis_too_big
  class: range
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, replace: [["axis: 0 ", "axis: 99 "]] }]
  expect: ["inputs/generic-wheel.yaml:14: steering.axis: found '99'; allowed a whole number in [0, 63]"]

- name: input_map_dead_zone_half
  class: range
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, replace: [["dead_zone: 0 ", "dead_zone: 0.5 "]] }]
  expect: ["inputs/generic-wheel.yaml:18: steering.dead_zone: found 0.5"]

- name: input_map_button_too_big
  class: range
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, replace: [["autopilot: 0", "autopilot: 200"]] }]
  expect: ["inputs/generic-wheel.yaml:", "buttons.autopilot: found '200'"]

- name: input_map_unknown_key
  class: range
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, replace: [["  quit: 5", "  quit: 5\n  horn: 6"]] }]
  expect: ["inputs/generic-wheel.yaml:", "buttons.horn: found unknown key"]

- name: input_map_on_the_command_line
  class: range
  kind: input_map
  command: drive corpus/truck.yaml --input wheel --input-map inputs/generic-wheel.yaml -o out
  files: [{ path: inputs/generic-wheel.yaml, replace: [["invert: false ", "invert: maybe "]] }]
  expect: ["inputs/generic-wheel.yaml:17: steering.invert: found 'maybe'"]

- name: input_map_duplicate_key
  class: duplicates
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, replace: [["  axis: 0 ", "  axis: 0\n  axis: 3 "]] }]
  expect: ["inputs/generic-wheel.yaml:15: steering.axis: found 'axis' a second time (first at line 14)"]

- name: input_map_second_document
  class: duplicates
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, append: "---\nname: other wheel\n" }]
  expect: ["inputs/generic-wheel.yaml:", "found a second YAML document (the first starts at line 7)"]

- name: input_map_empty_file
  class: located
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, text: "# fill in with iwdsim devices --watch\n" }]
  expect: ["inputs/generic-wheel.yaml: found an empty file"]

- name: input_map_is_a_folder
  class: located
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: corpus/human.yaml, replace: [["input_map: ../inputs/generic-wheel.yaml", "input_map: ../inputs"]] }]
  expect: ["inputs: found a folder, not a regular file"]

- name: input_map_missing_file
  class: located
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: corpus/human.yaml, replace: [["input_map: ../inputs/generic-wheel.yaml", "input_map: ../inputs/nowhere.yaml"]] }]
  expect: ["inputs/nowhere.yaml: found no readable file"]

- name: input_map_dev_zero
  class: limits
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: corpus/human.yaml, replace: [["input_map: ../inputs/generic-wheel.yaml", "input_map: /dev/zero"]] }]
  expect: ["/dev/zero: found a character device, not a regular file"]

- name: input_map_over_4_mib
  class: limits
  kind: input_map
  command: drive corpus/human.yaml -o out
  check: corpus/human.yaml
  files: [{ path: inputs/generic-wheel.yaml, repeat: "# ballast ballast ballast ballast ballast\n", times: 110000 }]
  expect: ["inputs/generic-wheel.yaml: found a file of", "at most 4 MiB"]

# ---------------------------------------------------------------------------------------------
# `iwdsim drive` options (docs/interface.md, "iwdsim drive"): refused at the start, before the
# window opens, so no display is needed; an output the drive could not write at its end is
# refused here instead of discarding the drive.

- name: drive_screenshot_time_not_a_number
  class: messages
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot abc:driver:shot.png
  expect: ["error: --screenshot: found 'abc:driver:shot.png' (the time 'abc' is not a number); allowed T_S:CAMERA:FILE.png, with T_S the simulated time in seconds (a number >= 0) and CAMERA one of driver, chase, top"]

- name: drive_screenshot_time_with_trailing_text
  class: messages
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot 3s:driver:shot.png
  expect: ["error: --screenshot: found '3s:driver:shot.png' (the time '3s' is not a number)"]

- name: drive_screenshot_time_negative
  class: messages
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot=-1:driver:shot.png
  expect: ["error: --screenshot: found '-1:driver:shot.png' (the time -1 is not >= 0)"]

- name: drive_screenshot_too_few_parts
  class: messages
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot 3:shot.png
  expect: ["error: --screenshot: found '3:shot.png' (not three parts separated by ':')"]

- name: drive_screenshot_camera_unknown
  class: messages
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot 3:side:shot.png
  expect: ["error: --screenshot: found '3:side:shot.png' (the camera 'side' is none of driver, chase, top)"]

- name: drive_screenshot_no_file
  class: messages
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot "3:driver:"
  expect: ["error: --screenshot: found '3:driver:' (no file name)"]

- name: drive_screenshot_is_a_folder
  class: output
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot 3:driver:corpus
  expect: ["error: corpus: found a folder (--screenshot names a file)"]

- name: drive_screenshot_through_a_file
  class: output
  kind: cli
  command: drive corpus/truck.yaml -o out --screenshot 3:driver:corpus/truck.yaml/shot.png
  expect: ["error: corpus/truck.yaml/shot.png: found a path through", "which is not a folder"]

- name: drive_screenshot_read_only_folder
  class: output
  kind: cli
  not_root: true
  command: drive corpus/truck.yaml -o out --screenshot 3:driver:ro/shot.png
  files: [{ path: ro, dir: true, mode: "0555" }]
  expect: ["error: ro/shot.png: ", "which this user cannot write"]

- name: drive_stats_through_a_file
  class: output
  kind: cli
  command: drive corpus/truck.yaml -o out --stats corpus/truck.yaml/stats.json
  expect: ["error: corpus/truck.yaml/stats.json: found a path through", "which is not a folder"]

- name: drive_stats_read_only_folder
  class: output
  kind: cli
  not_root: true
  command: drive corpus/truck.yaml -o out --stats ro/stats.json
  files: [{ path: ro, dir: true, mode: "0555" }]
  expect: ["error: ro/stats.json: ", "which this user cannot write"]

- name: drive_window_too_small
  class: range
  kind: cli
  command: drive corpus/truck.yaml -o out --width 0
  expect: ["error: --width: found 0; allowed a whole number of pixels in [64, 16384]"]

- name: drive_window_too_tall
  class: range
  kind: cli
  command: drive corpus/truck.yaml -o out --height 100000
  expect: ["error: --height: found 100000; allowed a whole number of pixels in [64, 16384]"]

- name: drive_without_a_display
  class: messages
  kind: cli
  note: without DISPLAY and SDL_VIDEODRIVER, SDL falls back to its offscreen driver (no window, no keyboard); only a driver asked for by name is taken
  env: DISPLAY= WAYLAND_DISPLAY= SDL_VIDEODRIVER=
  command: drive corpus/truck.yaml -o out --fake-clock --quit-at-s 1
  expect: ["error: no display for the window", "hint: `iwdsim drive` needs a display with OpenGL 3.3", "`iwdsim run` runs the same scenario in batch"]

# ---------------------------------------------------------------------------------------------
# command-line options: --seed, --set, -o and the parser

- name: seed_minus_one
  class: seed
  kind: cli
  run: corpus/truck.yaml --seed -1
  check: ~
  expect: ["error: command line: --seed: found '-1'; allowed a whole number in [0, 2147483647]"]

- name: seed_two_to_the_64
  class: seed
  kind: cli
  run: corpus/truck.yaml --seed 18446744073709551616
  check: ~
  expect: ["error: command line: --seed: found '18446744073709551616'; allowed a whole number in [0, 2147483647]"]

- name: seed_above_int32
  class: seed
  kind: cli
  run: corpus/truck.yaml --seed 2147483648
  check: ~
  expect: ["error: command line: --seed: found '2147483648'"]

- name: seed_text
  class: seed
  kind: cli
  run: corpus/truck.yaml --seed abc
  check: ~
  expect: ["error: command line: --seed: found 'abc'"]

- name: seed_exponent
  class: seed
  kind: cli
  run: corpus/truck.yaml --seed 1e3
  check: ~
  expect: ["error: command line: --seed: found '1e3'"]

- name: seed_empty
  class: seed
  kind: cli
  run: "corpus/truck.yaml --seed ''"
  check: ~
  expect: ["error: command line: --seed: found ''"]

- name: seed_of_route_command
  class: seed
  kind: cli
  command: route --road soil-compacted --length-m 10 --seed -1 -o r.csv
  expect: ["error: command line: --seed: found '-1'"]

- name: seed_set_on_the_route
  class: seed
  kind: cli
  run: corpus/road.yaml --set route.seed=-1
  check: ~
  expect: ["error: --set route.seed=-1: found '-1'; allowed a whole number in [0, 2147483647]"]

- name: set_not_a_number
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.mass_kg=abc
  check: ~
  expect: ["error: --set vehicle.mass_kg=abc: found 'abc'; allowed a number in [100, 1e+06]"]

- name: set_index_past_the_end
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.axles.9.track_m=1
  check: ~
  expect: ["error: --set vehicle.axles.9.track_m=1: found '9' as an index of 'vehicle.axles' (a list of 2 items); allowed an index in [0, 1]"]

- name: set_negative_index
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.axles.-1.track_m=1
  check: ~
  expect: ["error: --set vehicle.axles.-1.track_m=1: found '-1' as an index of 'vehicle.axles'"]

- name: set_text_index
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.axles.front.track_m=1
  check: ~
  expect: ["error: --set vehicle.axles.front.track_m=1: found 'front' as an index"]

- name: set_empty_value
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.mass_kg=
  check: ~
  expect: ["error: --set vehicle.mass_kg=: found an empty value"]

- name: set_unknown_key
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.mas_kg=1
  check: ~
  expect: ["error: --set vehicle.mas_kg=1: found unknown key 'mas_kg'"]

- name: set_unknown_section
  class: set
  kind: cli
  run: corpus/truck.yaml --set nosuch.key=1
  check: ~
  expect: ["error: --set nosuch.key=1: nosuch: found unknown key 'nosuch'; allowed one of: driver, environment, initial, output, route, solver, stop, vehicle"]

- name: set_no_key
  class: set
  kind: cli
  run: corpus/truck.yaml --set =1
  check: ~
  expect: ["error: --set =1: found no key before '='"]

- name: set_no_equals_sign
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.mass_kg
  check: ~
  expect: ["error: --set vehicle.mass_kg: found no key before '='; allowed KEY.PATH=VALUE"]

- name: set_list_for_a_number
  class: set
  kind: cli
  run: "corpus/truck.yaml --set 'vehicle.mass_kg=[1, 2]'"
  check: ~
  expect: ["error: --set vehicle.mass_kg=[1, 2]: found a list of 2 items; allowed a number in [100, 1e+06]"]

- name: set_through_a_value
  class: set
  kind: cli
  run: corpus/truck.yaml --set vehicle.name.x=1
  check: ~
  expect: ["error: --set vehicle.name.x=1: found a value ('truck-4x4') at 'vehicle.name', not a mapping or list"]

- name: set_scenario_key_out_of_range
  class: set
  kind: cli
  run: corpus/truck.yaml --set stop.time_s=-1
  check: ~
  expect: ["error: --set stop.time_s=-1: found -1; allowed a number in (0, 86400]"]

- name: set_open_loop_table_item
  class: set
  kind: cli
  note: the value came from --set, so the line names the option (not line 4 of the file, which holds 0.5)
  run: corpus/truck.yaml --set driver.h.0.1=50
  check: ~
  expect: ["error: --set driver.h.0.1=50: ", "found 50 (at t_s 0); allowed a number in [-1, 1]"]

- name: output_user_folder_is_refused_and_untouched
  class: output
  kind: cli
  check: ~
  files: [{ path: out/thesis.tex, text: "\\documentclass{book}\n" }, { path: out/figures/a.pdf, text: "%PDF-1.4\n" }]
  expect: ["error: out: found a folder that iwdsim did not write (it holds 'figures' and 1 more, no manifest.json)", "allowed an absent or empty folder, or an earlier iwdsim result"]

- name: output_result_with_a_user_file_is_refused
  class: output
  kind: cli
  check: ~
  previous: true
  files: [{ path: out/notes.txt, text: "my notes on the run\n" }]
  expect: ["error: out: found an iwdsim result that also holds 'notes.txt', which iwdsim did not write"]

- name: output_manifest_is_a_fifo
  class: output
  kind: cli
  note: a fifo in place of the earlier result's manifest.json blocked `run -o` until SIGKILL; it is refused unopened, by name
  check: ~
  previous: true
  files: [{ path: out/manifest.json, fifo: true }]
  expect: ["error: out/manifest.json: found a fifo (named pipe), not a regular file", "hint: name a new folder with -o"]

- name: output_manifest_format_not_text
  class: messages
  kind: cli
  note: a manifest.json whose format is a number made the JSON library's value() throw (exit 1, library text)
  check: ~
  previous: true
  files: [{ path: out/manifest.json, text: "{\"format\": 1, \"files\": {}}\n" }]
  expect: ["error: out: found a manifest.json that is not iwdsim's"]

- name: output_is_a_regular_file
  class: output
  kind: cli
  check: ~
  files: [{ path: out, text: "not a folder\n" }]
  expect: ["error: out: found a file"]

- name: output_read_only_parent
  class: output
  kind: cli
  check: ~
  not_root: true
  out: ro/out
  files: [{ path: ro, dir: true, mode: "0555" }]
  expect: ["error: ro/out: ", "which this user cannot write"]

- name: output_read_only_previous_result
  class: output
  kind: cli
  check: ~
  not_root: true
  previous: true
  files: [{ path: out, dir: true, mode: "0555" }]
  expect: ["error: out: "]

- name: output_through_a_device
  class: output
  kind: cli
  check: ~
  out: /dev/null/out
  expect: ["error: /dev/null/out: found a path through '/dev/null', which is not a folder"]

- name: output_empty_path
  class: output
  kind: cli
  check: ~
  out: "''"
  expect: ["found an empty output path"]

- name: output_name_too_long
  class: output
  kind: cli
  check: ~
  out: xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx
  expect: ["found a name of 238 characters; allowed names of at most 223 characters"]

- name: output_bad_input_over_a_previous_result
  class: output
  kind: vehicle
  note: a refused vehicle leaves the earlier result in -o byte for byte
  previous: true
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["mass_kg: 12000", "mass_kg: -5"]] }]
  expect: ["truck-4x4.yaml:4: vehicle.mass_kg: found -5"]

- name: output_route_to_a_folder
  class: output
  kind: cli
  command: route --road soil-compacted --length-m 10 -o corpus
  expect: ["found a folder (-o names a file)"]

- name: output_route_read_only_folder
  class: output
  kind: cli
  not_root: true
  command: route --road soil-compacted --length-m 10 -o ro/r.csv
  files: [{ path: ro, dir: true, mode: "0555" }]
  expect: ["ro/r.csv", "which this user cannot write"]

- name: output_xodr_through_a_device
  class: output
  kind: cli
  command: route --road soil-compacted --length-m 10 -o r.csv --xodr /dev/null/r.xodr
  expect: ["/dev/null/r.xodr: found a path through '/dev/null', which is not a folder"]

- name: output_drive_into_a_user_folder
  class: output
  kind: cli
  command: drive corpus/truck.yaml -o mine
  files: [{ path: mine/thesis.tex, text: "\\documentclass{book}\n" }]
  expect: ["error: mine: found a folder that iwdsim did not write"]

- name: route_length_beyond_ten_thousand_km
  class: limits
  kind: cli
  command: route --road soil-compacted --length-m 1e12 -o r.csv
  expect: ["--length-m: found 1e+12"]

- name: route_length_negative
  class: range
  kind: cli
  command: route --road soil-compacted --length-m -5 -o r.csv
  expect: ["--length-m"]

- name: route_two_roads
  class: range
  kind: cli
  command: route --road soil-compacted --road-file roads/gravel.yaml --length-m 10 -o r.csv
  parser: true
  expect: ["--road excludes --road-file"]

- name: unknown_option
  class: range
  kind: cli
  run: corpus/truck.yaml --sed 1
  check: ~
  parser: true
  expect: ["The following arguments were not expected: 1 --sed"]

- name: unknown_command
  class: range
  kind: cli
  command: simulate corpus/truck.yaml
  parser: true
  expect: ["A subcommand is required"]

- name: report_malformed_summary
  class: located
  kind: cli
  note: the manifest is updated to match, so the report reads the file and refuses it by line and column
  previous: true
  command: report out
  files: [{ path: out/summary.json, text: "{\n  \"distance_m\": 12,\n  \"x\": nope\n}\n", rehash: true }]
  expect: ["out/summary.json:3:9: found malformed JSON at 'o'", "allowed a summary.json written by iwdsim run"]

- name: report_summary_changed_behind_the_manifest
  class: located
  kind: cli
  previous: true
  command: report out
  files: [{ path: out/summary.json, text: "{}\n" }]
  expect: ["summary.json"]

- name: report_folder_without_a_manifest
  class: located
  kind: cli
  command: report corpus
  expect: ["corpus"]

- name: report_missing_folder
  class: located
  kind: cli
  command: report nowhere
  expect: ["error: nowhere: found no such folder; allowed a folder written by `iwdsim run`"]

# Nonsense that used to run with exit 0 (a wrong result, not an error): ranges where physics or
# numerics require them (docs/interface.md, "Limits").

- name: nonsense_stop_time_below_a_frame
  class: nonsense
  kind: scenario
  note: a stop before the first frame ends reported a coolant of -273.15 degC
  files: [{ path: corpus/truck.yaml, replace: [["stop: { time_s: 1 }", "stop: { time_s: 1.0e-9 }"]] }]
  expect: ["corpus/truck.yaml:5: stop.time_s: found 1e-09 (shorter than one frame, solver.frame_s = 0.01 s); allowed a number >= 0.01"]

- name: nonsense_solver_atol_huge
  class: nonsense
  kind: scenario
  note: atol 1e30 made every step a whole frame and the energy balance -1 % off without a word
  files: [{ path: corpus/truck.yaml, append: "solver: { atol: 1.0e30 }\n" }]
  expect: ["corpus/truck.yaml:6: solver.atol: found 1.0e30; allowed a number in [1e-14, 0.001]"]

- name: nonsense_solver_rtol_loose
  class: nonsense
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "solver: { rtol: 0.05 }\n" }]
  expect: ["corpus/truck.yaml:6: solver.rtol: found 0.05; allowed a number in [1e-10, 0.001]"]

- name: nonsense_centre_of_mass_ahead_of_the_front_axle
  class: nonsense
  kind: vehicle
  note: the rear wheels carried no load throughout
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["cg_x_from_rear_m: 1.8", "cg_x_from_rear_m: 104.0"]] }]
  expect: ["truck-4x4.yaml:6: vehicle.cg_x_from_rear_m: found 104 (not behind the first axle, axles[0].x_from_rear_m = 4); allowed a number in (0, 4)"]

- name: nonsense_centre_of_mass_behind_the_rear_axle
  class: nonsense
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["cg_x_from_rear_m: 1.8", "cg_x_from_rear_m: -0.5"]] }]
  expect: ["truck-4x4.yaml:6: vehicle.cg_x_from_rear_m: found -0.5 (not ahead of the last axle, axles[1].x_from_rear_m = 0); allowed a number in (0, 4)"]

- name: nonsense_centre_of_mass_on_the_road
  class: nonsense
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["cg_height_m: 1.2", "cg_height_m: 0"]] }]
  expect: ["truck-4x4.yaml:7: vehicle.cg_height_m: found 0; allowed a number in [0.1, 10]"]

- name: nonsense_road_correlation_length_tiny
  class: nonsense
  kind: road
  note: passed check, and the route writer wrote -nan rows
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["correlation_length_m: 80 ", "correlation_length_m: 1e-200 "]] }]
  expect: ["roads/soil-compacted.yaml:25: curvature.correlation.correlation_length_m: found 1e-200; allowed a number in [1, 1e+07]"]

- name: nonsense_road_wavelength_below_two_nodes
  class: nonsense
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["wavelength_m: 300 ", "wavelength_m: 0.5 "]] }]
  expect: ["roads/soil-compacted.yaml:26: curvature.correlation.wavelength_m: found 0.5; allowed a number in [2, 1e+07]"]

- name: nonsense_route_spacing_longer_than_the_route
  class: nonsense
  kind: cli
  note: a spacing beyond the length wrote a one-row route
  command: route --road soil-compacted --length-m 100 --spacing-m 1e306 -o r.csv
  expect: ["error: command line: --spacing-m: found 1e+306 (longer than the route, --length-m 100); allowed a number in (0, 100]"]

# Messages that misled: a non-finite or huge number is told as such, with the whole range.

- name: messages_vehicle_mass_inf
  class: messages
  kind: vehicle
  note: used to say "allowed a number > 0", which .inf is
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["mass_kg: 12000", "mass_kg: .inf"]] }]
  expect: ["truck-4x4.yaml:4: vehicle.mass_kg: found .inf; allowed a finite number in [100, 1e+06]"]

- name: messages_vehicle_mass_beyond_1e300
  class: messages
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["mass_kg: 12000", "mass_kg: 1e306"]] }]
  expect: ["truck-4x4.yaml:4: vehicle.mass_kg: found 1e306; allowed a finite number in [100, 1e+06]"]

- name: messages_solver_atol_inf
  class: messages
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "solver: { atol: .inf }\n" }]
  expect: ["corpus/truck.yaml:6: solver.atol: found .inf; allowed a finite number in [1e-14, 0.001]"]

- name: messages_frame_beyond_1e300
  class: messages
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "solver: { frame_s: 1.0e306 }\n" }]
  expect: ["corpus/truck.yaml:6: solver.frame_s: found 1.0e306; allowed a finite number in [0.0001, 1]"]

- name: messages_road_min_radius_inf
  class: messages
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["min_radius_m: 30 ", "min_radius_m: .inf "]] }]
  expect: ["roads/soil-compacted.yaml:22: curvature.min_radius_m: found .inf; allowed a finite number in [1, 1e+07]"]

- name: messages_route_length_inf
  class: messages
  kind: cli
  command: route --road soil-compacted --length-m inf -o r.csv
  expect: ["error: command line: --length-m: found inf; allowed a finite number in (0, 1e+07] (10 000 km)"]

- name: messages_replay_h_inf
  class: messages
  kind: replay_csv
  run: corpus/replay.yaml
  files: [{ path: corpus/rec.csv, replace: [["0.5,0.2,0.1,0", "0.5,inf,0.1,0"]] }]
  expect: ["corpus/rec.csv:3: h: found 'inf'; allowed a finite number"]

- name: messages_route_grade_beyond_1e300
  class: messages
  kind: route_csv
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, replace: [["100,0,0.01,0.8,0.015", "100,0,1e306,0.8,0.015"]] }]
  expect: ["corpus/route.csv:3: grade: found 1e+306; allowed a number in (-1, 1)"]

- name: messages_route_unknown_road_preset
  class: messages
  kind: cli
  note: used to blame a file called "road"
  command: route --road moon-dust --length-m 10 -o r.csv
  expect: ["error: command line: --road: found unknown preset 'moon-dust'; allowed one of gravel"]

- name: battery_starts_below_its_minimum
  class: range
  kind: vehicle
  note: a battery (docs/model.md §8) whose initial state of charge is at or below soc_min would stop the run before its first frame
  run: scenarios/trace-bolt-udds.yaml
  check: vehicles/bolt-2017.yaml
  same_errors: false
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["soc_initial: 0.98", "soc_initial: 0.05"]] }]
  expect: ["bolt-2017.yaml:54: ", "battery.soc_initial: found 0.05; allowed a number in (0.05, 0.98]: above soc_min, at most soc_max"]

- name: battery_without_capacity
  class: range
  kind: vehicle
  run: scenarios/trace-bolt-udds.yaml
  check: vehicles/bolt-2017.yaml
  same_errors: false
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["  capacity_kwh: 60 ", "  capacity_kwhh: 60 "]] }]
  expect: ["bolt-2017.yaml:53: ", "battery.capacity_kwh: found no value (missing key)", "battery.capacity_kwhh: found unknown key"]

- name: battery_resistance_too_high_for_its_power
  class: range
  kind: vehicle
  note: 400 V behind 1 Ω gives at most V²/(4R) = 40 kW at the terminal, below the 160 kW asked
  run: scenarios/trace-bolt-udds.yaml
  check: vehicles/bolt-2017.yaml
  same_errors: false
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["  loss_model: round_trip\n  round_trip_efficiency: 0.97   # FASTSim essRoundTripEff\n", "  loss_model: internal_resistance\n  internal_resistance_ohm: 1\n  ocv: { soc: [0, 1], voltage_v: [400, 400] }\n"]] }]
  expect: ["bolt-2017.yaml:57: ", "battery.max_discharge_power_kw: found 160 (not below V_min² / (4 R_int) = 40 kW, the most the terminal can give); allowed a number < 40"]

- name: efficiency_map_one_entry_short
  class: range
  kind: vehicle
  run: scenarios/trace-bolt-udds.yaml
  check: vehicles/bolt-2017.yaml
  same_errors: false
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["efficiency: [0.84, 0.86, ", "efficiency: [0.86, "]] }]
  expect: ["bolt-2017.yaml:39: ", "motor.loss.efficiency_map: found 10 efficiency values for 11 power fractions; allowed >= 2 power fractions and one efficiency per power fraction"]

# ---------------------------------------------------------------------------------------------
# campaign folders (docs/campaigns.md §3): damaged or foreign state files, resumed or merged; plans
# that set a key every job overrides, or count past the cap

- name: campaign_state_without_format
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: format: found no value (missing key); allowed a campaign-state.json written by iwdsim campaign']

- name: campaign_state_without_format_version
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: format_version: found no value (missing key); allowed a campaign-state.json written by iwdsim campaign']

- name: campaign_state_without_plan
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: plan: found no value (missing key); allowed a campaign-state.json written by iwdsim campaign']

- name: campaign_state_without_plan_hash
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: plan_hash: found no value (missing key); allowed a campaign-state.json written by iwdsim campaign']

- name: campaign_state_without_build_id
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: build_id: found no value (missing key); allowed a campaign-state.json written by iwdsim campaign']

- name: campaign_state_without_jobs
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "shard": null}' }
  expect: ['error: camp/campaign-state.json: jobs: found no value (missing key); allowed a campaign-state.json written by iwdsim campaign']

- name: campaign_state_without_shard
  class: nonsense
  kind: cli
  note: 'a damaged state file: every key is checked before any is used (a missing shard was a crash)'
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1}' }
  expect: ['error: camp/campaign-state.json: shard: found no value (missing key); allowed a campaign-state.json written by iwdsim campaign']

- name: campaign_state_format_of_wrong_type
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": 7, "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: format: found a number (7); allowed text']

- name: campaign_state_format_version_of_wrong_type
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": "1", "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: format_version: found text (''1''); allowed an integer in [0, 1073741824]']

- name: campaign_state_plan_of_wrong_type
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": [], "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: plan: found a list of 0 items; allowed text']

- name: campaign_state_plan_hash_of_wrong_type
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": 12, "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: plan_hash: found a number (12); allowed text']

- name: campaign_state_build_id_of_wrong_type
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": null, "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: build_id: found null; allowed text']

- name: campaign_state_jobs_of_wrong_type
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": -1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: jobs: found a number (-1); allowed an integer in [0, 1000000]']

- name: campaign_state_shard_of_wrong_type
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": "1/3"}' }
  expect: ['error: camp/campaign-state.json: shard: found text (''1/3''); allowed null, or a list [I, N] of shard I of N']

- name: campaign_state_truncated
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "pl' }
  expect: ['error: camp/campaign-state.json:1:61: found malformed JSON (it ends too early)']

- name: campaign_state_empty
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '' }
  expect: ['error: camp/campaign-state.json:1:1: found malformed JSON (it ends too early)']

- name: campaign_state_not_an_object
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '["iwdsim-campaign-state"]' }
  expect: ['error: camp/campaign-state.json: found a list of 1 item; allowed a campaign-state.json']

- name: campaign_state_of_another_program
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-result", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp/campaign-state.json: format: found text (''iwdsim-result''); allowed iwdsim-campaign-state, a campaign''s state']

- name: campaign_state_of_another_plan
  class: nonsense
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
  expect: ['error: camp: found a campaign started with another plan, or with scenario files that have changed since (plan hash 0, this plan''s ']

- name: campaign_state_is_a_folder
  class: limits
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, dir: true }
  expect: ['error: camp/campaign-state.json: found a folder, not a regular file']

- name: campaign_state_is_a_fifo
  class: limits
  kind: cli
  note: 'a fifo blocked the command until SIGKILL'
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/campaign-state.json, fifo: true }
  expect: ['error: camp/campaign-state.json: found a fifo (named pipe), not a regular file']

- name: campaign_state_is_a_symlink
  class: limits
  kind: cli
  command: campaign corpus/campaign.yaml -o camp
  files:
    - { path: camp/state-copy.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": null}' }
    - { path: camp/campaign-state.json, symlink: state-copy.json }
  expect: ['error: camp/campaign-state.json: found a symbolic link, not a regular file']

- name: merge_shard_of_one_element
  class: nonsense
  kind: cli
  note: 'merge read past the end of a one-element shard'
  command: campaign merge shard1 -o merged
  files:
    - { path: shard1/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": [1]}' }
  expect: ['error: shard1/campaign-state.json: shard: found a list of 1 item; allowed null, or a list [I, N] of shard I of N']

- name: merge_shard_beyond_its_count
  class: nonsense
  kind: cli
  command: campaign merge shard1 -o merged
  files:
    - { path: shard1/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": [4, 3]}' }
  expect: ['error: shard1/campaign-state.json: shard[0]: found a number (4); allowed an integer in [0, 3]']

- name: merge_shard_zero
  class: nonsense
  kind: cli
  command: campaign merge shard1 -o merged
  files:
    - { path: shard1/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": [0, 3]}' }
  expect: ['error: shard1/campaign-state.json: shard[0]: found a number (0); allowed a shard number from 1 to N']

- name: merge_shard_count_text
  class: nonsense
  kind: cli
  command: campaign merge shard1 -o merged
  files:
    - { path: shard1/campaign-state.json, text: '{"format": "iwdsim-campaign-state", "format_version": 1, "plan": "{work}/corpus/campaign.yaml", "plan_hash": "0", "build_id": "0", "jobs": 1, "shard": [1, "three"]}' }
  expect: ['error: shard1/campaign-state.json: shard[1]: found text (''three''); allowed an integer in [0, 100000]']

- name: merge_state_is_a_fifo
  class: limits
  kind: cli
  command: campaign merge shard1 -o merged
  files:
    - { path: shard1/campaign-state.json, fifo: true }
  expect: ['error: shard1/campaign-state.json: found a fifo (named pipe), not a regular file']

- name: merge_of_a_folder_without_state
  class: nonsense
  kind: cli
  command: campaign merge shard1 -o merged
  files:
    - { path: shard1/notes.txt, text: mine }
  expect: ['error: shard1: found a folder that iwdsim campaign did not start (no campaign-state.json)']

- name: plan_roads_and_a_grid_over_route_road
  class: located
  kind: cli
  note: 'every job ran the grid''s road while its row was labelled with the roads: name'
  command: campaign corpus/p.yaml -o camp
  check: corpus/p.yaml
  files:
    - { path: corpus/p.yaml, text: "scenario: ../scenarios/paper-8x8-soil.yaml\nseeds: 1\nroads: [gravel, soil-compacted]\ndesign:\n  grid:\n    route.road: [gravel, soil-compacted]\n" }
  expect: ['error: corpus/p.yaml:6: design.grid.route.road: found a key the campaign sets itself (every job''s route.road is its road from roads:); allowed the roads in roads:, or a design over route.road without roads:']

- name: plan_grid_over_route_seed
  class: located
  kind: cli
  command: campaign corpus/p.yaml -o camp
  check: corpus/p.yaml
  files:
    - { path: corpus/p.yaml, text: "scenario: ../scenarios/paper-8x8-soil.yaml\nseeds: 1..2\ndesign:\n  grid:\n    route.seed: [5, 6]\n" }
  expect: ['error: corpus/p.yaml:5: design.grid.route.seed: found a key the campaign sets itself (every job''s route.seed is its seed from seeds:); allowed the routes'' seeds in seeds:']

- name: plan_grid_over_output_rate
  class: located
  kind: cli
  command: campaign corpus/p.yaml -o camp
  check: corpus/p.yaml
  files:
    - { path: corpus/p.yaml, text: "scenario: ../scenarios/paper-8x8-soil.yaml\nseeds: 1\ndesign:\n  grid:\n    output.rate_hz: [10, 20]\n" }
  expect: ['error: corpus/p.yaml:5: design.grid.output.rate_hz: found a key the campaign sets itself (every job runs with output.rate_hz 0 (no time series))']

- name: plan_set_route_seed
  class: located
  kind: cli
  command: campaign corpus/p.yaml -o camp
  check: corpus/p.yaml
  files:
    - { path: corpus/p.yaml, text: "scenario: ../scenarios/paper-8x8-soil.yaml\nseeds: 1\nset: { route.seed: 3 }\n" }
  expect: ['error: corpus/p.yaml:3: set.route.seed: found ''3'', a key the campaign sets itself']

- name: plan_grid_of_2_to_the_64_points
  class: located
  kind: cli
  note: 'the count wrapped round to 0 jobs: check said ok, campaign wrote empty results and refused its own folder'
  command: campaign corpus/p.yaml -o camp
  check: corpus/p.yaml
  files:
    - { path: corpus/p.yaml, text: "scenario: ../scenarios/paper-8x8-soil.yaml\nseeds: 1\ndesign:\n  grid:\n    vehicle.k0: [1, 2]\n    vehicle.k1: [1, 2]\n    vehicle.k2: [1, 2]\n    vehicle.k3: [1, 2]\n    vehicle.k4: [1, 2]\n    vehicle.k5: [1, 2]\n    vehicle.k6: [1, 2]\n    vehicle.k7: [1, 2]\n    vehicle.k8: [1, 2]\n    vehicle.k9: [1, 2]\n    vehicle.k10: [1, 2]\n    vehicle.k11: [1, 2]\n    vehicle.k12: [1, 2]\n    vehicle.k13: [1, 2]\n    vehicle.k14: [1, 2]\n    vehicle.k15: [1, 2]\n    vehicle.k16: [1, 2]\n    vehicle.k17: [1, 2]\n    vehicle.k18: [1, 2]\n    vehicle.k19: [1, 2]\n    vehicle.k20: [1, 2]\n    vehicle.k21: [1, 2]\n    vehicle.k22: [1, 2]\n    vehicle.k23: [1, 2]\n    vehicle.k24: [1, 2]\n    vehicle.k25: [1, 2]\n    vehicle.k26: [1, 2]\n    vehicle.k27: [1, 2]\n    vehicle.k28: [1, 2]\n    vehicle.k29: [1, 2]\n    vehicle.k30: [1, 2]\n    vehicle.k31: [1, 2]\n    vehicle.k32: [1, 2]\n    vehicle.k33: [1, 2]\n    vehicle.k34: [1, 2]\n    vehicle.k35: [1, 2]\n    vehicle.k36: [1, 2]\n    vehicle.k37: [1, 2]\n    vehicle.k38: [1, 2]\n    vehicle.k39: [1, 2]\n    vehicle.k40: [1, 2]\n    vehicle.k41: [1, 2]\n    vehicle.k42: [1, 2]\n    vehicle.k43: [1, 2]\n    vehicle.k44: [1, 2]\n    vehicle.k45: [1, 2]\n    vehicle.k46: [1, 2]\n    vehicle.k47: [1, 2]\n    vehicle.k48: [1, 2]\n    vehicle.k49: [1, 2]\n    vehicle.k50: [1, 2]\n    vehicle.k51: [1, 2]\n    vehicle.k52: [1, 2]\n    vehicle.k53: [1, 2]\n    vehicle.k54: [1, 2]\n    vehicle.k55: [1, 2]\n    vehicle.k56: [1, 2]\n    vehicle.k57: [1, 2]\n    vehicle.k58: [1, 2]\n    vehicle.k59: [1, 2]\n    vehicle.k60: [1, 2]\n    vehicle.k61: [1, 2]\n    vehicle.k62: [1, 2]\n    vehicle.k63: [1, 2]\n" }
  expect: ['error: corpus/p.yaml:5: design.grid: found 1.845e+19 design points (the product of the numbers of values of 64 keys); allowed at most 1000000 design points']

- name: campaign_folder_below_a_file
  class: output
  kind: cli
  note: 'an unwritable campaign folder was a raw filesystem error and exit status 1'
  command: campaign corpus/campaign.yaml -o corpus/truck.yaml/camp
  expect: ['corpus/truck.yaml/camp']
# physical ranges of traces and runs, battery limits (docs/interface.md "Trace files", "Scenario
# files", docs/model.md §8); every accepted case's outputs hold only finite numbers

- name: trace_speed_1e308
  class: range
  kind: trace_csv
  note: gave inf in timeseries.csv and null ratings with exit 0
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "3,1e308,0\n" }]
  expect: ["corpus/trace.csv:5: speed_mps: found 1e+308 m/s; allowed a speed in [0, 150] m/s (540 km/h)"]

- name: trace_one_sample_1e300
  class: range
  kind: trace_csv
  note: one sample of 1e300 m/s reported 0 s outside the band
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, replace: [["1,0.5,0", "1,1e300,0"]] }]
  expect: ["corpus/trace.csv:3: speed_mps: found 1e+300 m/s; allowed a speed in [0, 150] m/s"]

- name: trace_speed_at_its_bound_runs
  class: range
  kind: trace_csv
  note: 150 m/s is the highest speed a trace may ask; the truck cannot follow it, which is no error
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, text: "t_s,speed_mps\n0,0\n2,150\n" }]
  status: 0
  stop_reason: end of trace

- name: trace_ending_after_a_day
  class: range
  kind: trace_csv
  note: a trace ending at 1e9 s simulated for 31 years
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "1e9,1,0\n" }]
  expect: ["corpus/trace.csv:5: t_s: found 1e+09 s; allowed a time of at most 86400 s (one day: the longest run iwdsim simulates)"]

- name: trace_shorter_than_a_frame
  class: range
  kind: trace_csv
  note: a trace of 5 ms with 10 ms frames ran one frame past its end, or none; refused at the scenario's driver.file
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, text: "t_s,speed_mps\n0,0\n0.005,0.1\n" }]
  expect: ["corpus/trace.yaml:3: driver.file: found a trace of 0.005 s (shorter than one frame, solver.frame_s = 0.01 s); allowed a trace whose last time is at least one frame, >= 0.01 s"]

- name: trace_between_frames_runs_to_the_next_frame_end
  class: range
  kind: trace_csv
  note: a trace of 15 ms with 10 ms frames runs two frames, to the first frame end at or after its end
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, text: "t_s,speed_mps\n0,0\n0.015,0.1\n" }]
  status: 0
  stop_reason: end of trace

- name: scenario_stop_time_beyond_a_day
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["stop: { time_s: 1 }", "stop: { time_s: 1e9 }"]] }]
  expect: ["corpus/truck.yaml:5: stop.time_s: found 1e9; allowed a number in (0, 86400]"]

- name: scenario_stop_distance_beyond_10000_km
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["stop: { time_s: 1 }", "stop: { distance_m: 1e12 }"]] }]
  expect: ["corpus/truck.yaml:5: stop.distance_m: found 1e12; allowed a number in (0, 1e+07]"]

- name: scenario_route_length_beyond_10000_km
  class: range
  kind: scenario
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["length_m: 500,", "length_m: 1e12,"]] }]
  expect: ["corpus/road.yaml:4: route.length_m: found 1e12; allowed a number in (0, 1e+07]"]

- name: scenario_constant_road_beyond_10000_km
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["{ length_m: 500 }", "{ length_m: 1e12 }"]] }]
  expect: ["corpus/truck.yaml:3: route.constant.length_m: found 1e12; allowed a number in (0, 1e+07]"]

- name: scenario_convergence_tolerance_beyond_range
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, replace: [["stop: { time_s: 1 }", "stop: { time_s: 1, convergence: { tolerance_kmh: 1e300 } }"]] }]
  expect: ["corpus/truck.yaml:5: stop.convergence.tolerance_kmh: found 1e300; allowed a number in (0, 100]"]

- name: scenario_finite_route_without_stop
  class: range
  kind: scenario
  note: was refused for want of stop although the route's end is enough
  files: [{ path: corpus/truck.yaml, replace: [["{ length_m: 500 }", "{ length_m: 20 }"], ["stop: { time_s: 1 }\n", "solver: { frame_s: 0.05 }\noutput: { rate_hz: 20 }\n"]] }]
  status: 0
  stop_reason: end of route

- name: scenario_endless_route_without_stop
  class: range
  kind: scenario
  note: an endless route has no end of its own
  run: corpus/road.yaml
  files: [{ path: corpus/road.yaml, replace: [["length_m: 500, ", ""], ["stop: { time_s: 1 }\n", ""]] }]
  expect: ["corpus/road.yaml", "stop: found no value (missing key)"]

- name: battery_auxiliary_beyond_its_discharge_limit
  class: range
  kind: vehicle
  note: 1000 kW of auxiliary load were drawn through a 160 kW discharge limit without a word
  run: scenarios/trace-bolt-udds.yaml
  check: vehicles/bolt-2017.yaml
  same_errors: false
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["auxiliary_power_kw: 0.25", "auxiliary_power_kw: 1000"]] }]
  expect: ["bolt-2017.yaml:61: ", "battery.auxiliary_power_kw: found 1000 (not below battery.max_discharge_power_kw = 160); allowed a number < 160: the auxiliary load is drawn through the discharge limit"]

- name: battery_resistance_auxiliary_beyond_the_matched_load
  class: range
  kind: vehicle
  note: 400 V behind 0.1 Ω gives at most 400 kW; an auxiliary load of 500 kW ran with a loss equal to what it delivered
  run: scenarios/trace-bolt-udds.yaml
  check: vehicles/bolt-2017.yaml
  same_errors: false
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["  loss_model: round_trip\n  round_trip_efficiency: 0.97   # FASTSim essRoundTripEff\n  auxiliary_power_kw: 0.25", "  loss_model: internal_resistance\n  internal_resistance_ohm: 0.1\n  ocv: { soc: [0, 1], voltage_v: [400, 400] }\n  auxiliary_power_kw: 500"]] }]
  expect: ["bolt-2017.yaml:62: ", "battery.auxiliary_power_kw: found 500 (not below battery.max_discharge_power_kw = 160)"]

- name: battery_capacity_1e_9
  class: range
  kind: vehicle
  note: reported a state of charge of -707
  run: scenarios/trace-bolt-udds.yaml
  check: vehicles/bolt-2017.yaml
  same_errors: false
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["  capacity_kwh: 60 ", "  capacity_kwh: 1e-9 "]] }]
  expect: ["bolt-2017.yaml:53: ", "battery.capacity_kwh: found 1e-9; allowed a number in [0.001, 100000]"]

- name: battery_of_1_wh_ends_empty_at_its_minimum
  class: range
  kind: vehicle
  note: the Bolt with 1 Wh follows a trace to 10 m/s in 2 s; no frame takes the state of charge below soc_min, whatever the capacity
  run: corpus/trace.yaml
  files:
    - { path: vehicles/bolt-2017.yaml, replace: [["  capacity_kwh: 60 ", "  capacity_kwh: 0.001 "]] }
    - { path: corpus/trace.yaml, replace: [["../vehicles/truck-4x4.yaml", "../vehicles/bolt-2017.yaml"]] }
    - { path: corpus/trace.csv, text: "t_s,speed_mps\n0,0\n2,10\n" }
  status: 0
  stop_reason: "battery empty: state of charge 0.0500 at or below battery.soc_min = 0.05"

- name: battery_overloaded_by_the_motors_losses_at_zero_torque
  class: range
  kind: vehicle
  note: a 10 kW battery with an 8.6 kW auxiliary load; rolling down a 20 % grade, the four motors' standing, iron and windage losses pass the limit, which no torque factor can hold
  files:
    - { path: vehicles/truck-4x4.yaml, append: "battery: { capacity_kwh: 10, max_discharge_power_kw: 10, max_charge_power_kw: 10, auxiliary_power_kw: 8.6 }\n" }
    - { path: corpus/truck.yaml, replace: [["{ length_m: 500 }", "{ length_m: 500, grade: -0.2 }"], ["stop: { time_s: 1 }", "stop: { time_s: 3 }"]] }
  status: 0
  stop_reason: "battery overloaded: the auxiliary load and the motors' losses at zero torque need 10 kW, 0.422 W beyond battery.max_discharge_power_kw = 10"

- name: battery_overloaded_before_the_first_frame
  class: range
  kind: vehicle
  note: at 10 km/h the motors' losses at zero torque and the 9 kW auxiliary load already pass the 10 kW limit; the run of no frame still writes only numbers
  files:
    - { path: vehicles/truck-4x4.yaml, append: "battery: { capacity_kwh: 10, max_discharge_power_kw: 10, max_charge_power_kw: 10, auxiliary_power_kw: 9 }\n" }
    - { path: corpus/truck.yaml, append: "initial: { speed_kmh: 10 }\n" }
  status: 0
  stop_reason: "battery overloaded: the auxiliary load and the motors' losses at zero torque need 10.53 kW, 531 W beyond battery.max_discharge_power_kw = 10"

- name: trace_followed_by_a_vehicle_that_cannot_move
  class: range
  kind: trace_csv
  note: motors of 1 N·m leave the truck standing (below the 0.03 m/s of the J2951 filter) while the trace asks 1 m/s; the ratings are still numbers
  run: corpus/trace.yaml
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["max_torque_nm: 800", "max_torque_nm: 1"], ["max_power_kw: 60", "max_power_kw: 0.001"]] }]
  status: 0
  stop_reason: end of trace

- name: vehicle_gear_ratio_1e300
  class: range
  kind: vehicle
  note: ran with exit 0 and a null kinetic energy in summary.json (i_g² J_rotor infinite)
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["ratio: 12", "ratio: 1e300"]] }]
  expect: ["truck-4x4.yaml:20: vehicle.gear.ratio: found 1e300; allowed a number in [0.1, 100]"]
# The formats kit (io/csv.hpp, io/json_file.hpp): numbers are whole cells, quoted fields end,
# and every JSON file read back is a regular file, parsed with its depth bounded, whose values
# are checked by type.

- name: trace_number_with_a_space_inside
  class: nonsense
  kind: trace_csv
  note: blanks inside a number were dropped, so '1 0' was read as 10 m/s
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, append: "3,1 0,0\n" }]
  expect: ["corpus/trace.csv:5: speed_mps: found '1 0'; allowed a finite number"]

- name: route_number_with_a_space_inside
  class: nonsense
  kind: route_csv
  note: blanks inside a number were dropped, so '0. 5' was read as 0.5
  run: corpus/route.yaml
  files: [{ path: corpus/route.csv, append: "1000,0,0. 5,0.02,0\n" }]
  expect: ["corpus/route.csv:", "found '0. 5'; allowed a finite number"]

- name: trace_quoted_field_that_does_not_end
  class: located
  kind: trace_csv
  run: corpus/trace.yaml
  files: [{ path: corpus/trace.csv, text: "\"t_s,speed_mps\n0,0\n1,1\n" }]
  expect: ["corpus/trace.csv:1: found a quoted field that does not end"]

- name: report_manifest_fifo
  class: limits
  kind: cli
  note: a fifo in place of manifest.json blocked the command past SIGTERM; it is refused unopened
  previous: true
  command: report out
  files: [{ path: out/manifest.json, fifo: true }]
  expect: ["out/manifest.json: found a fifo (named pipe), not a regular file"]

- name: report_manifest_without_files
  class: located
  kind: cli
  previous: true
  command: report out
  files: [{ path: out/manifest.json, text: "{\"format\": \"iwdsim-result\", \"format_version\": 1}\n" }]
  expect: ["out/manifest.json: files: found no value (missing key); allowed the manifest.json iwdsim writes"]

- name: report_manifest_entry_of_another_type
  class: messages
  kind: cli
  note: an entry's size as text gave the JSON library's type_error and exit 1
  previous: true
  command: report out
  files: [{ path: out/manifest.json, text: "{\"format\": \"iwdsim-result\", \"files\": {\"summary.json\": {\"sha256\": \"0\", \"size_bytes\": \"big\"}}}\n" }]
  expect: ["out/manifest.json: files.summary.json.size_bytes: found text ('big'); allowed an integer in"]

- name: report_summary_nested_too_deep
  class: limits
  kind: cli
  previous: true
  command: report out
  files: [{ path: out/summary.json, text: "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[", rehash: true }]
  expect: ["out/summary.json:1:65: found JSON nested more than 64 deep"]

- name: report_summary_of_other_types
  class: messages
  kind: cli
  note: a value of another type gave the JSON library's type_error and exit 1
  previous: true
  command: report out
  files: [{ path: out/summary.json, text: "{\"duration_s\": \"long\"}\n", rehash: true }]
  expect: ["out/summary.json: duration_s: found text ('long'); allowed a number or null"]
# sizing plans (docs/sizing.md, docs/interface.md "The contract of `iwdsim size`"): the truck,
# two seeds, one free variable; refused at the plan's line before any job runs

- name: sizing_key_empty
  class: located
  kind: sizing_plan
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: truck.yaml\nseeds: 1..2\nfree:\n  - { key: '', min: 0.5, max: 1, tolerance: 0.1 }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:4: free[0].key: found '' (an empty key); allowed a dotted scenario key path"]

- name: sizing_key_every_job_sets
  class: nonsense
  kind: sizing_plan
  note: every job runs with output.rate_hz 0, so the variable would change nothing
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: truck.yaml\nseeds: 1..2\nfree:\n  - { key: output.rate_hz, min: 10, max: 50, tolerance: 1 }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:4: free[0].key: found 'output.rate_hz', which every job sets to 0 (no time series per job); allowed a key that sizing leaves free"]

- name: sizing_swept_key_route_seed
  class: nonsense
  kind: sizing_plan
  note: every job runs with its seed of seeds:, so the swept values would be labels of what did not run
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: truck.yaml\nseeds: 1..2\nfree:\n  - { key: motor_scale, min: 0.5, max: 1, tolerance: 0.1 }\n  - { key: route.seed, values: [3, 4] }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:5: free[1].key: found 'route.seed', which every job sets to its seed of seeds:"]

- name: sizing_more_jobs_than_the_cap
  class: limits
  kind: sizing_plan
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: truck.yaml\nseeds: 1..10001\nfree:\n  - { key: motor_scale, min: 0.5, max: 1, tolerance: 0.1 }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:2: seeds: found up to 1000100 jobs (1 case × 100 candidates × 1 road × 10001 seeds); allowed at most 1000000 jobs"]

- name: sizing_swept_values_times_seeds_over_the_cap
  class: limits
  kind: sizing_plan
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: truck.yaml\nseeds: 1..2001\nfree:\n  - { key: motor_scale, min: 0.5, max: 1, tolerance: 0.1 }\n  - { key: vehicle.mass_kg, values: [10000, 11000, 12000, 13000, 14000] }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:2: seeds: found up to 1000500 jobs (5 cases × 100 candidates × 1 road × 2001 seeds)"]

- name: sizing_key_not_a_path
  class: located
  kind: sizing_plan
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: truck.yaml\nseeds: 1..2\nfree:\n  - { key: vehicle..mass_kg, min: 1, max: 2, tolerance: 0.1 }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:4: free[0].key: found 'vehicle..mass_kg'; allowed a dotted scenario key path"]

# ---------------------------------------------------------------------------------------------
# motor datasheets (docs/motors.md): corpus/motor.yaml and its map corpus/motor-map.csv, named
# by the truck's corpus/truck-datasheet.yaml, run through corpus/datasheet.yaml

- name: datasheet_efficiency_above_one
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["1000,0.80,0.85", "1000,1.2,0.85"]] }]
  expect: ["corpus/motor-map.csv:4: map: found 1.2 at 1000 rpm, -800 N·m; allowed an efficiency in (0, 1]"]

- name: datasheet_efficiency_zero
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["1000,0.80,0.85", "1000,0,0.85"]] }]
  expect: ["corpus/motor-map.csv:4: map: found 0 at 1000 rpm, -800 N·m; allowed an efficiency in (0, 1]"]

- name: datasheet_speed_axis_not_increasing
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["2500,0.88", "900,0.88"]] }]
  expect: ["corpus/motor-map.csv:5: map: found speed 900 rpm (not above the one before); allowed speeds strictly increasing"]

- name: datasheet_torque_axis_not_increasing
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["-400,0,400", "-400,400,0"]] }]
  expect: ["corpus/motor-map.csv:1: map: found torque 0 N·m (not above the one before); allowed torques strictly increasing"]

- name: datasheet_map_hole
  class: located
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["1000,0.80,0.85", "1000,,0.85"]] }]
  expect: ["corpus/motor-map.csv:4: -800: found ''; allowed a finite number"]

- name: datasheet_map_ragged_row
  class: located
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["1000,0.80,0.85", "1000,0.85"]] }]
  expect: ["corpus/motor-map.csv:4: found 5 values; allowed 6 values, one per header column"]

- name: datasheet_map_cell_not_finite
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["1000,0.80,0.85", "1000,inf,0.85"]] }]
  expect: ["corpus/motor-map.csv:4: -800: found 'inf'; allowed a finite number"]

- name: datasheet_map_does_not_cover_the_peak_curve
  class: range
  kind: motor_datasheet
  note: the generating peak is 700 N·m; a map to -600 N·m would be clamped where the motor runs
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor-map.csv, replace: [["torque_nm,-800", "torque_nm,-600"]] }]
  expect: ["corpus/motor-map.csv:1: map: found torques from -600 to 800 N·m; allowed torques from at most -700 (the generating peak) to at least 800 N·m (the motoring peak)"]

- name: datasheet_unknown_key
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["data_voltage_v: 400\n", "data_voltage_v: 400\nvoltage_v: 400\n"]] }]
  expect: ["corpus/motor.yaml:7: voltage_v: found unknown key 'voltage_v'"]

- name: datasheet_missing_required_key
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["source: tests/cli/bad_input/files/motor.yaml (made up for the corpus)\n", ""]] }]
  expect: ["corpus/motor.yaml:3: source: found no value (missing key); allowed text"]

# data_voltage_v may be left out (unknown: no voltage scaling, docs/motors.md "Voltage"), but 0
# is not a way to say so
- name: datasheet_data_voltage_zero
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["data_voltage_v: 400\n", "data_voltage_v: 0\n"]] }]
  expect: ["corpus/motor.yaml:6: data_voltage_v: found 0; allowed a number in (0, 5000]"]

- name: datasheet_curve_lengths_disagree
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["motoring_nm: [800, 800, 400, 229, 115]", "motoring_nm: [800, 800, 400, 229]"]] }]
  expect: ["corpus/motor.yaml:11: peak_torque.motoring_nm: found 4 torques; allowed 5 torques, one per speed_rpm entry"]

- name: datasheet_peak_curve_short_of_the_top_speed
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["  speed_rpm: [0, 700, 1400, 2500, 5000]", "  speed_rpm: [0, 700, 1400, 2500, 4500]"]] }]
  expect: ["corpus/motor.yaml:10: peak_torque.speed_rpm: found a last speed of 4500; allowed a last speed of max_speed_rpm = 5000"]

- name: datasheet_negative_short_time_torque
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["[0, 5000], torque_nm: [600, 90]", "[0, 5000], torque_nm: [600, -90]"]] }]
  expect: ["corpus/motor.yaml:17: short_time[0].torque_nm[1]: found '-90'; allowed a number >= 0"]

- name: datasheet_wrong_format
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["format: iwdsim-motor-1", "format: iwdsim-motor-2"]] }]
  expect: ["corpus/motor.yaml:3: format: found 'iwdsim-motor-2'; allowed one of iwdsim-motor-1"]

- name: datasheet_thermal_key_out_of_range
  class: range
  kind: motor_datasheet
  note: read through the vehicle's cooling table, so the words are the cooling keys' words
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["  file: motor-map.csv\n", "  file: motor-map.csv\nthermal: { winding_capacity_jpk: 4600, stator_capacity_jpk: 38500, r_winding_stator_kpw: -0.02, r_stator_coolant_kpw: 0.003 }\n"]] }]
  expect: ["corpus/motor.yaml:22: thermal.r_winding_stator_kpw: found -0.02; allowed a number in [1e-06, 10]"]

- name: datasheet_copper_half_given
  class: range
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/motor.yaml, replace: [["  file: motor-map.csv\n", "  file: motor-map.csv\ncopper: { reference_c: 20, phase_resistance_ohm: 0.01 }\n"]] }]
  expect: ["corpus/motor.yaml:22: copper.torque_constant_nmpa: found no value (missing key); allowed a number > 0"]

- name: datasheet_mixed_with_the_motor_key_it_replaces
  class: nonsense
  kind: motor_datasheet
  note: the datasheet's peak curve sets the max torque; a second value would say two things of one quantity
  run: corpus/datasheet.yaml
  files: [{ path: corpus/truck-datasheet.yaml, replace: [["  datasheet: motor.yaml\n", "  datasheet: motor.yaml\n  max_torque_nm: 800\n"]] }]
  expect: ["corpus/truck-datasheet.yaml:16: vehicle.motor.max_torque_nm: found a key the datasheet motor.yaml replaces"]

- name: datasheet_mixed_with_a_loss_section
  class: nonsense
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/truck-datasheet.yaml, replace: [["  datasheet: motor.yaml\n", "  datasheet: motor.yaml\n  loss: { k_c: 0.01 }\n"]] }]
  expect: ["corpus/truck-datasheet.yaml:16: vehicle.motor.loss: found motor.loss beside a datasheet"]

- name: datasheet_file_missing
  class: located
  kind: motor_datasheet
  run: corpus/datasheet.yaml
  files: [{ path: corpus/truck-datasheet.yaml, replace: [["  datasheet: motor.yaml\n", "  datasheet: motors.yaml\n"]] }]
  expect: ["corpus/motors.yaml: found no readable file"]
# the motor's thermal network (docs/model.md §4.3): copper coefficient, derating, inverter

- name: vehicle_copper_reference_out_of_range
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["max_speed_rpm: 5000\n", "max_speed_rpm: 5000\n  loss: { copper_reference_c: 400 }\n"]] }]
  expect: ["truck-4x4.yaml:19: vehicle.motor.loss.copper_reference_c: found 400; allowed a number in [-50, 250]"]

- name: vehicle_copper_coefficient_not_a_boolean
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["max_speed_rpm: 5000\n", "max_speed_rpm: 5000\n  loss: { copper_temperature_coefficient: maybe }\n"]] }]
  expect: ["truck-4x4.yaml:19: vehicle.motor.loss.copper_temperature_coefficient: found 'maybe'; allowed true or false"]

- name: vehicle_map_includes_inverter_not_a_boolean
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["max_speed_rpm: 5000\n", "max_speed_rpm: 5000\n  loss: { map_includes_inverter: 3 }\n"]] }]
  expect: ["truck-4x4.yaml:19: vehicle.motor.loss.map_includes_inverter: found '3'; allowed true or false"]

- name: vehicle_derate_start_above_the_winding_limit
  class: range
  kind: vehicle
  note: "derating falls linearly from derate_start_c to zero at winding_limit_c (docs/model.md §4.3); a start at or above the limit has no slope"
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ncooling: { winding_model: true, derate_start_c: 160 }"]] }]
  expect: ["truck-4x4.yaml:25: vehicle.cooling.derate_start_c: found 160 (not below cooling.winding_limit_c = 155); allowed a number < 155"]

- name: vehicle_derating_not_a_boolean
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ncooling: { winding_model: true, derating: often }"]] }]
  expect: ["truck-4x4.yaml:25: vehicle.cooling.derating: found 'often'; allowed true or false"]

- name: vehicle_derate_start_out_of_range
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ncooling: { derate_start_c: 10 }"]] }]
  expect: ["truck-4x4.yaml:25: vehicle.cooling.derate_start_c: found 10; allowed a number in [20, 300]"]

- name: vehicle_inverter_coolant_order_unknown
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  coolant_order: sideways\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.coolant_order: found 'sideways'; allowed one of before_motor, after_motor"]

- name: vehicle_inverter_torque_constant_zero
  class: range
  kind: vehicle
  note: the phase current is |T| / k_t
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  torque_constant_nmpa: 0\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.torque_constant_nmpa: found 0; allowed a number in [0.01, 100]"]

- name: vehicle_inverter_dc_voltage_negative
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  dc_voltage_v: -600\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.dc_voltage_v: found -600; allowed a number in [12, 2000]"]

- name: vehicle_inverter_conduction_v_too_large
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  conduction_v: 20\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.conduction_v: found 20; allowed a number in [0, 10]"]

- name: vehicle_inverter_conduction_ohm_negative
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  conduction_ohm: -1\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.conduction_ohm: found -1; allowed a number in [0, 1]"]

- name: vehicle_inverter_switching_factor_too_large
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  switching_factor: 0.5\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.switching_factor: found 0.5; allowed a number in [0, 0.1]"]

- name: vehicle_inverter_capacity_zero
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  capacity_jpk: 0\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.capacity_jpk: found 0; allowed a number in [10, 1e+06]"]

- name: vehicle_inverter_resistance_zero
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  r_coolant_kpw: 0\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.r_coolant_kpw: found 0; allowed a number in [1e-05, 10]"]

- name: vehicle_inverter_coolant_volume_text
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  coolant_volume_l: lots\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.coolant_volume_l: found 'lots'; allowed a number in [0.001, 100]"]

- name: vehicle_inverter_unknown_key
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter:\n  dc_volts: 600\n"]] }]
  expect: ["truck-4x4.yaml:26: vehicle.inverter.dc_volts: found unknown key 'dc_volts'"]

- name: vehicle_inverter_not_a_mapping
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0 }\ninverter: 600\n"]] }]
  expect: ["truck-4x4.yaml:25: vehicle.inverter: found '600'; allowed a mapping of keys"]
# Physical ranges: every number of every table has bounds a real vehicle, driver, road or run
# cannot leave (core/vehicle_params.cpp, driver/auto_driver_params.cpp); one absurd value each.

- name: range_vehicle_wheel_inertia_tiny
  class: range
  kind: vehicle
  note: a wheel of 1e-6 kg·m² made the handling map's integration stall for minutes
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["wheel_inertia_kgm2: 20", "wheel_inertia_kgm2: 1e-300"]] }]
  expect: ["truck-4x4.yaml:8: vehicle.wheel_inertia_kgm2: found 1e-300; allowed a number in [0.1, 10000]"]

- name: range_axle_track_huge
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["x_from_rear_m: 4.0, track_m: 2.0", "x_from_rear_m: 4.0, track_m: 1e300"]] }]
  expect: ["truck-4x4.yaml:10: vehicle.axles[0].track_m: found 1e300; allowed a number in [0.5, 5]"]

- name: range_tyre_radius_tiny
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["rolling_radius_m: 0.5", "rolling_radius_m: 1e-300"]] }]
  expect: ["truck-4x4.yaml:13: vehicle.tyre.rolling_radius_m: found 1e-300; allowed a number in [0.1, 2]"]

- name: range_motor_torque_huge
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["max_torque_nm: 800", "max_torque_nm: 1e300"]] }]
  expect: ["truck-4x4.yaml:16: vehicle.motor.max_torque_nm: found 1e300; allowed a number in [1, 100000]"]

- name: range_motor_loss_windage_huge
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["  max_speed_rpm: 5000\n", "  max_speed_rpm: 5000\n  loss: { k_w: 1e300 }\n"]] }]
  expect: ["truck-4x4.yaml:19: vehicle.motor.loss.k_w: found 1e300; allowed a number in [0, 1]"]

- name: range_gear_efficiency_tiny
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["efficiency: 0.97", "efficiency: 1e-300"]] }]
  expect: ["truck-4x4.yaml:21: vehicle.gear.efficiency: found 1e-300; allowed a number in [0.5, 1]"]

- name: range_slip_limiter_band_tiny
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, append: "slip_limiter: { slip_band: 1e-300 }\n" }]
  expect: ["truck-4x4.yaml:25: vehicle.slip_limiter.slip_band: found 1e-300; allowed a number in [0.01, 1]"]

- name: range_steering_ratio_huge
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["ratio: 18", "ratio: 1e300"]] }]
  expect: ["truck-4x4.yaml:23: vehicle.steering.ratio: found 1e300; allowed a number in [1, 100]"]

- name: range_aero_air_density_tiny
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["aero: { cda_m2: 5.0 }", "aero: { cda_m2: 5.0, air_density_kgpm3: 1e-300 }"]] }]
  expect: ["truck-4x4.yaml:24: vehicle.aero.air_density_kgpm3: found 1e-300; allowed a number in [0.3, 2]"]

- name: range_cooling_flow_huge
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, append: "cooling: { flow_lpm: 1e300 }\n" }]
  expect: ["truck-4x4.yaml:25: vehicle.cooling.flow_lpm: found 1e300; allowed a number in [0.1, 10000]"]

- name: range_cab_eye_height_tiny
  class: range
  kind: vehicle
  files: [{ path: vehicles/truck-4x4.yaml, append: "cab: { eye_height_m: 1e-300 }\n" }]
  expect: ["truck-4x4.yaml:25: vehicle.cab.eye_height_m: found 1e-300; allowed a number in [0.3, 10]"]

- name: range_centre_of_mass_beyond_1e300
  class: range
  kind: vehicle
  note: its range is the axles'; beyond 1e300 the reader refuses it before, saying why
  files: [{ path: vehicles/truck-4x4.yaml, replace: [["cg_x_from_rear_m: 1.8", "cg_x_from_rear_m: 1e306"]] }]
  expect: ["truck-4x4.yaml:6: vehicle.cg_x_from_rear_m: found 1e306; allowed a finite number (at most 1e300 in magnitude)"]

- name: range_battery_efficiency_tiny
  class: range
  kind: vehicle
  run: scenarios/trace-bolt-udds.yaml
  files: [{ path: vehicles/bolt-2017.yaml, replace: [["round_trip_efficiency: 0.97", "round_trip_efficiency: 1e-300"]] }]
  expect: ["bolt-2017.yaml:60: vehicle.battery.round_trip_efficiency: found 1e-300; allowed a number in [0.5, 1]"]

- name: range_driver_yaw_lag_huge
  class: range
  kind: scenario
  note: the driver's prediction takes yaw_lag_s / frame_s steps each frame; 1e300 s overflowed the count
  run: scenarios/paper-8x8-soil.yaml
  files: [{ path: scenarios/paper-8x8-soil.yaml, replace: [["driver: { type: auto, qualification: average }", "driver: { type: auto, qualification: average, yaw_lag_s: 1e300 }"]] }]
  expect: ["paper-8x8-soil.yaml:5: driver.yaw_lag_s: found 1e300; allowed a number in [0.01, 10]"]

- name: range_road_sigma_curvature_huge
  class: range
  kind: road
  run: corpus/road.yaml
  files: [{ path: roads/soil-compacted.yaml, replace: [["sigma_k_per_m: 0.0115", "sigma_k_per_m: 1e300"]] }]
  expect: ["roads/soil-compacted.yaml:21: curvature.sigma_k_per_m: found 1e300; allowed a number in [0, 1]"]

- name: range_scenario_rtol_tiny
  class: range
  kind: scenario
  files: [{ path: corpus/truck.yaml, append: "solver: { rtol: 1e-300 }\n" }]
  expect: ["corpus/truck.yaml:6: solver.rtol: found 1e-300; allowed a number in [1e-10, 0.001]"]

# ---------------------------------------------------------------------------------------------
# catalogue sizing plans (docs/sizing.md "Catalogue sizing"): a list of motor datasheets as the
# free variable, the truck with a datasheet motor (corpus/datasheet.yaml); refused at the plan's
# line before any job runs

- name: sizing_catalogue_datasheet_missing
  class: located
  kind: sizing_plan
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: datasheet.yaml\nseeds: 1..2\nfree:\n  - { key: vehicle.motor.datasheet, catalogue: [motor.yaml, missing.yaml], order: rated_power }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:4: free[0].catalogue[1]: found 'missing.yaml' (no such file: ", "allowed a list of one or more motor datasheet files (docs/motors.md), each once, relative to the plan's folder"]

- name: sizing_catalogue_empty
  class: range
  kind: sizing_plan
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: datasheet.yaml\nseeds: 1..2\nfree:\n  - { key: vehicle.motor.datasheet, catalogue: [] }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:4: free[0].catalogue: found an empty list; allowed a list of one or more motor datasheet files"]

- name: sizing_catalogue_order_unknown
  class: range
  kind: sizing_plan
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: datasheet.yaml\nseeds: 1..2\nfree:\n  - { key: vehicle.motor.datasheet, catalogue: [motor.yaml], order: price }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:4: free[0].order: found 'price'"]

- name: sizing_catalogue_on_a_key_not_a_datasheet
  class: located
  kind: sizing_plan
  note: a catalogue's candidates are motor datasheets; a gear ratio is not one
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: datasheet.yaml\nseeds: 1..2\nfree:\n  - { key: vehicle.gear.ratio, catalogue: [motor.yaml], order: rated_power }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:4: free[0].catalogue: found a catalogue on key 'vehicle.gear.ratio'; allowed a catalogue only with key vehicle.motor.datasheet"]

- name: sizing_catalogue_with_motor_scale
  class: located
  kind: sizing_plan
  note: a datasheet motor's torque and power are its datasheet's, which motor_scale would contradict
  command: size corpus/size.yaml -o out
  check: corpus/size.yaml
  files: [{ path: corpus/size.yaml, text: "scenario: datasheet.yaml\nseeds: 1..2\nfree:\n  - { key: vehicle.motor.datasheet, catalogue: [motor.yaml], order: rated_power }\n  - { key: motor_scale, values: [0.5, 1] }\ntargets:\n  - { figure: distance_m, statistic: mean, at_least: 1 }\n" }]
  expect: ["size.yaml:5: free[1].key: found 'motor_scale' beside a catalogue"]

# OpenDRIVE routes (route: { opendrive: ... }; corpus/xodr.yaml on corpus/road.xodr: road 1,
# junction J with connecting road 10, road 2)

- name: opendrive_malformed_xml
  class: located
  kind: opendrive
  run: corpus/xodr.yaml
  files: [{ path: corpus/road.xodr, replace: [["</junction>", "</junktion>"]] }]
  expect: ["corpus/road.xodr:21:", "found malformed XML (Start-end tags mismatch); allowed an OpenDRIVE file (XML)"]

- name: opendrive_unknown_geometry_type
  class: located
  kind: opendrive
  run: corpus/xodr.yaml
  files: [{ path: corpus/road.xodr, replace: [["<arc curvature=\"0.001\"/>", "<clothoid curvature=\"0.001\"/>"]] }]
  expect: ["corpus/road.xodr:11: road[id=10].planView.geometry: found unknown geometry type 'clothoid'; allowed one of line, arc, spiral, poly3, paramPoly3"]

- name: opendrive_missing_road
  class: located
  kind: opendrive
  run: corpus/xodr.yaml
  files: [{ path: corpus/xodr.yaml, replace: [["roads: [1, 2]", "roads: [1, 3]"]] }]
  expect: ["corpus/xodr.yaml:3: route.opendrive.roads: found road '3', which corpus/road.xodr does not have; allowed a road of the file: '1', '10', '2'"]

- name: opendrive_ambiguous_junction
  class: located
  kind: opendrive
  note: a second connecting road from road 1 to road 2; naming it (roads [1, 11, 2]) would resolve it
  run: corpus/xodr.yaml
  files:
    - path: corpus/road.xodr
      replace:
        - ["<connection id=\"0\"", "<connection id=\"1\" incomingRoad=\"1\" connectingRoad=\"11\" contactPoint=\"start\"/>\n<connection id=\"0\""]
        - ["<junction id=\"J\">", "<road id=\"11\" length=\"21\" junction=\"J\"><link><predecessor elementType=\"road\" elementId=\"1\" contactPoint=\"end\"/><successor elementType=\"road\" elementId=\"2\" contactPoint=\"start\"/></link><planView><geometry s=\"0\" x=\"100\" y=\"0\" hdg=\"0\" length=\"21\"><line/></geometry></planView></road>\n<junction id=\"J\">"]
  expect: ["corpus/road.xodr:20: junction[id=J]: found an ambiguous junction: connecting roads '11', '10' each lead from road '1' to road '2'; allowed roads: naming one of them between '1' and '2'"]

- name: opendrive_junction_loop
  class: located
  kind: opendrive
  run: corpus/xodr.yaml
  files:
    - { path: corpus/road.xodr, replace: [["<link><predecessor elementType=\"junction\" elementId=\"J\"/></link>", "<link><predecessor elementType=\"junction\" elementId=\"J\"/><successor elementType=\"road\" elementId=\"1\" contactPoint=\"start\"/></link>"]] }
    - { path: corpus/xodr.yaml, replace: [["roads: [1, 2]", "roads: [1, 2, 1]"]] }
  expect: ["corpus/road.xodr:15: road[id=2].link.successor: found a junction loop: road '1' comes again (1 -> 10 -> 2 -> 1); allowed a chain that takes each road once"]

- name: opendrive_invalid_georeference
  class: located
  kind: opendrive
  run: corpus/xodr.yaml
  files: [{ path: corpus/road.xodr, replace: [["<header/>", "<header><geoReference><![CDATA[+proj=nonsense +lat_0=50]]></geoReference></header>"]] }]
  expect: ["corpus/road.xodr:3: header.geoReference: found '+proj=nonsense +lat_0=50', which PROJ refuses", "allowed a PROJ string or CRS that PROJ can build (proj_create), or no geoReference"]

- name: opendrive_lane_missing
  class: range
  kind: opendrive
  run: corpus/xodr.yaml
  files: [{ path: corpus/xodr.yaml, replace: [["lane: -1", "lane: -2"]] }]
  expect: ["corpus/road.xodr:4: road[id=1].lanes.laneSection: found no lane -2 with width records in the section at s = 0; allowed a lane of the section: -1"]

- name: opendrive_road_and_roads
  class: range
  kind: opendrive
  run: corpus/xodr.yaml
  files: [{ path: corpus/xodr.yaml, replace: [["roads: [1, 2]", "road: 1, roads: [1, 2]"]] }]
  expect: ["corpus/xodr.yaml:3: route.opendrive: found both road and roads; allowed exactly one of road: ID or roads: [ID, ...]"]

- name: opendrive_route_command
  class: located
  kind: opendrive
  note: iwdsim route --scenario reads the OpenDRIVE file as a run does, and writes no CSV when it is refused
  command: route --scenario corpus/xodr.yaml -o r.csv
  files: [{ path: corpus/road.xodr, replace: [["length=\"80\"", "length=\"-80\""]] }]
  expect: ["corpus/road.xodr:14: road[id=2].length: found -80; allowed a length in (0, 100000] m"]

# GPS tracks (route: { gps: ... }, docs/routes.md §8): corpus/gps.yaml drives the truck on
# corpus/track.gpx; each case breaks the track (or the scenario's gps mapping) in one way

- name: gps_missing_elevation
  class: located
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/track.gpx, replace: [["<trkpt lat=\"45.0000900\" lon=\"7.0000000\"><ele>300.1</ele></trkpt>", "<trkpt lat=\"45.0000900\" lon=\"7.0000000\"></trkpt>"]] }]
  expect: ["track.gpx:6: ele: found no <ele> (elevation); allowed every point with its elevation [m]"]

- name: gps_nan_elevation
  class: located
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/track.gpx, replace: [["<ele>300.1</ele>", "<ele>NaN</ele>"]] }]
  expect: ["track.gpx:6: ele: found nan; allowed a finite elevation [m]"]

- name: gps_single_point
  class: located
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/track.gpx, text: "<?xml version=\"1.0\"?>\n<gpx version=\"1.0\">\n<trk><trkseg>\n<trkpt lat=\"45\" lon=\"7\"><ele>300</ele></trkpt>\n</trkseg></trk>\n</gpx>\n" }]
  expect: ["track.gpx:2: found a single point; allowed a track of at least 2 points"]

- name: gps_zero_length
  class: located
  kind: gps_track
  note: two fixes of a vehicle that never moved; duplicates are valid, a track of no length is not
  run: corpus/gps.yaml
  files: [{ path: corpus/track.gpx, text: "<?xml version=\"1.0\"?>\n<gpx version=\"1.0\">\n<trk><trkseg>\n<trkpt lat=\"45\" lon=\"7\"><ele>300</ele></trkpt>\n<trkpt lat=\"45\" lon=\"7\"><ele>301</ele></trkpt>\n</trkseg></trk>\n</gpx>\n" }]
  expect: ["track.gpx:4: found a track 0 m long in plan; allowed a track 1 m (two steps of the road grid) to 2000 km long"]

- name: gps_malformed_xml
  class: located
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/track.gpx, replace: [["</trkseg></trk>", "</trkseg>"]] }]
  expect: ["track.gpx:37: found malformed XML (Start-end tags mismatch); allowed a GPX 1.0 or 1.1 file"]

- name: gps_latitude_out_of_range
  class: range
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/track.gpx, replace: [["lat=\"45.0000900\"", "lat=\"95.0000900\""]] }]
  expect: ["track.gpx:6: lat: found 95.00009; allowed a latitude in [-90, 90] degrees"]

- name: gps_longitude_out_of_range
  class: range
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/track.gpx, replace: [["lon=\"7.0000000\"><ele>300.1", "lon=\"187.0000000\"><ele>300.1"]] }]
  expect: ["track.gpx:6: lon: found 187; allowed a longitude in [-180, 180] degrees"]

- name: gps_too_many_points
  class: limits
  kind: gps_track
  note: io::kMaxTrackPoints = 1 000 000; the point past it is named by its line (header + 1e6 rows)
  run: corpus/gps.yaml
  files:
    - { path: corpus/gps.yaml, replace: [["file: track.gpx", "file: track.csv"]] }
    - { path: corpus/track.csv, text: "lat,lon,ele\n" }
    - { path: corpus/track.csv, repeat: "45,7,300\n", times: 1000001 }
  expect: ["track.csv:1000002: found more than 1000000 points; allowed a track of 2 to 1000000 points (io::kMaxTrackPoints)"]

- name: gps_csv_without_elevation
  class: located
  kind: gps_track
  run: corpus/gps.yaml
  files:
    - { path: corpus/gps.yaml, replace: [["file: track.gpx", "file: track.csv"]] }
    - { path: corpus/track.csv, text: "lat,lon,time\n45,7,08:00\n45.001,7,08:01\n" }
  expect: ["track.csv:1: found no latitude, longitude or elevation column"]

- name: gps_smoothing_window_zero
  class: range
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/gps.yaml, replace: [["surface: secondary-paved", "surface: secondary-paved, smoothing: { window_m: 0 }"]] }]
  expect: ["gps.yaml:3: route.gps.smoothing.window_m: found 0; allowed a number in [1, 2000]"]

- name: gps_unknown_surface
  class: range
  kind: gps_track
  run: corpus/gps.yaml
  files: [{ path: corpus/gps.yaml, replace: [["surface: secondary-paved", "surface: moon-dust"]] }]
  expect: ["gps.yaml:3: route.gps.surface: found unknown preset 'moon-dust'"]

# iwdsim road fit (docs/routes.md "Fitting road statistics") and the empirical marginals of a
# road file

- name: road_fit_no_input_files
  class: nonsense
  kind: cli
  command: road fit -o fit.yaml --surface gravel
  expect: ["error: command line: FILE: found no measured road; allowed one or more measured roads"]

- name: road_fit_route_too_short
  class: range
  kind: route_csv
  note: the autocorrelation is fitted up to --max-lag-m (500 m), and needs 4 times that
  command: road fit corpus/route.csv -o fit.yaml --surface gravel
  expect: ["error: command line: FILE: found 500 m of measured road; allowed at least 2000 m (4 × --max-lag-m 500)"]

- name: road_fit_unknown_surface
  class: range
  kind: cli
  command: road fit corpus/route.csv -o fit.yaml --surface moon-dust
  expect: ["error: command line: --surface: found unknown preset 'moon-dust'; allowed one of gravel, highway-dry"]

- name: road_fit_output_is_a_folder
  class: output
  kind: cli
  command: road fit corpus/route.csv -o corpus --surface gravel
  expect: ["found a folder (-o names a file)"]

- name: road_quantiles_not_increasing
  class: range
  kind: road
  note: an empirical marginal's table is a quantile function, so it may not decrease
  command: route --road-file roads/fitted.yaml --length-m 100 -o r.csv
  files:
    - path: roads/fitted.yaml
      text: |
        name: fitted
        curvature:
          marginal: empirical
          min_radius_m: 40
          quantiles_per_m: [-0.02, -0.01, 0, 0.01, 0.005, 0.02]
          correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 }
        friction: { mu_min: 0.3, mu_max: 0.8, correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 } }
        resistance: { f_min: 0.01, f_max: 0.02, correlation: { model: exponential, correlation_length_m: 50, cutoff_wavelength_m: 10 } }
  expect: ["roads/fitted.yaml:5: curvature.quantiles_per_m[4]: found 0.005 (below quantiles_per_m[3] = 0.01); allowed a non-decreasing list"]
