//! Mobile-robot task modules from the lecture notes: odometry, maps, planners, localisation, SLAM, swarms, subsumption.
