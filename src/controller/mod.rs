//! The virtual controller: virtual clock, tasks and scheduler, signals, world zones and the PERS store (issue 5 onwards).
