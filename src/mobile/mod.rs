//! Reserved for the mobile-robot task modules of the lecture notes (odometry, maps, planners, localisation, SLAM, swarms, subsumption); nothing is built here yet.
