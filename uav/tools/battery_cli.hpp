#pragma once

/// `uav-sim battery ...`: argv[0] is "battery". Returns the exit status.
int battery_main(int argc, char** argv);
