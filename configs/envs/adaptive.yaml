# The main job's scenario: where an adaptive damper pays (README, "Why this scenario").
#
# The absorbers are retunable springs with +-8 % authority over their own frequency and no
# damping beyond their design value (damping setting 0..1 x nominal): the classical fix, tuning
# the absorber onto the cable's own frequency with extra damping (a tuned-mass damper), is out
# of reach, so a fixed setting must pick one structural frequency, and the wind, drifting by
# 6 % (log-OU, correlation time 2000 = 40 decisions), sweeps the shedding frequency across it.
# An adaptive damper moves the structure out of the wind's way.
extends: default
description: >-
  Paper Fig. 8 conductor with retunable absorbers (+-8 % in frequency, damping up to nominal)
  in a wind drifting by 6 % (log-OU): a fixed setting is crossed by the shedding frequency,
  an adaptive one can step aside.
actuation:
  frequency_range: 0.08
  damping_max: 1.0
wind:
  std: 0.06
