# ctest include file (tests/CMakeLists.txt): the tests of run bounds get a short timeout, so a
# run that never ends fails in a minute instead of stalling the suite for the folder's 600 s.
set_tests_properties(
  Bounds.DefaultTimeLimitIsTenSecondsPerMetreAndAtLeast600
  Bounds.StandingVehicleWithADistanceStopEndsWithNoProgressAfter120s
  Bounds.ConvergenceStopWithoutMotionEnds
  Bounds.AutomaticDriverWithoutGripEndsWithNoProgress
  Bounds.RunWithoutTimeStopEndsAtTheDefaultLimit
  Bounds.TruckOnA30PercentGradeRollsBackWithNegativeDistance
  Bounds.TruckThatCannotHoldTheGradeEndsFiveMetresBelowItsFurthestPoint
  Bounds.AutomaticDriverOnAGradeItCannotClimbRollsBack
  Bounds.OpenEndedRunKeepsNoBoundOfOurs
  Scenario.FrameShorterThanATenthOfAMillisecondIsRefused
  CmdRoute.LengthBeyondTenThousandKilometresIsRefusedAtOnce
  PROPERTIES TIMEOUT 60)
