# The paper's 8x8 (Table 1) on a measured road: a real GPS track of 7.5 km through Los Angeles
# (roads/gps/strava-morning-ride.gpx, roads/gps/strava-morning-ride.SOURCE.md), smoothed with the
# default windows (docs/routes.md §8), on a secondary paved surface (μ and f the means of the
# preset's ranges); average driver, coolant flow 40 l/min, ambient 40 °C.
vehicle: ../vehicles/paper-8x8.yaml
route: { gps: { file: ../roads/gps/strava-morning-ride.gpx, surface: secondary-paved } }
driver: { type: auto, qualification: average }
environment: { ambient_c: 40 }
solver: { rtol: 1.0e-6, atol: 1.0e-8, frame_s: 0.01 }
output: { rate_hz: 10 }
