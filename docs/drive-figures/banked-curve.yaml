# The figure chase-banked-opendrive.png of docs/drive.md: a test road written for it (a 120 m
# straight, then a left arc of radius 120 m banked into the turn, superelevation falling to -0.1
# rad over 80..140 m; three 3.75 m driving lanes, shoulders, a border and a sidewalk), driven by
# the autopilot:
#   SDL_VIDEODRIVER=offscreen iwdsim drive docs/drive-figures/banked-curve.yaml -o out --fake-clock
#     --autopilot --width 1000 --height 560 --screenshot 16:chase:chase-banked-opendrive.png --quit-at-s 17
vehicle: ../../vehicles/paper-8x8.yaml
route: { opendrive: { file: banked-curve.xodr, road: "1", lane: -1, surface: highway-dry } }
driver: { type: auto }
stop: { distance_m: 330 }
