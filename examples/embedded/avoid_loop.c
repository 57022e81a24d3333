/* A fixed-step control loop around the generated avoider, as a flight controller would
   run it: the rulebase rules/uav_avoidance.json (the paper's Tables 1 and 2) generated
   into generated/uav_avoidance.h and .c by
       fuzzy codegen rules/uav_avoidance.json --out examples/embedded/generated
   and nothing else but <math.h> and <stdio.h> (for the report).

   A UAV flies along the x axis at 60 ft/s; a circular obstacle of radius 40 ft sits on
   the path 400 ft ahead. Every 50 ms the "sensor" gives the distance d from the UAV to
   the obstacle's nearest point and the bearing alpha of that point relative to the
   heading; within 150 ft and ahead of the UAV the avoider commands the speed and the
   heading change, otherwise the UAV steers back to the path. First-order lags stand in
   for the autopilots. Exit status 0 when the UAV passed the obstacle without touching it
   and is back near the path. Built and run by the tests (codegen.example_embedded). */
#include <math.h>
#include <stdio.h>

#include "generated/uav_avoidance.h"

static double wrap(double a) {
  const double pi = 3.141592653589793;
  while (a > pi) a -= 2.0 * pi;
  while (a <= -pi) a += 2.0 * pi;
  return a;
}

int main(void) {
  const double dt = 0.05, tau_heading = 0.5, tau_speed = 1.0;
  const double cx = 400.0, cy = 10.0, radius = 40.0, sensor_range = 150.0;
  double x = 0.0, y = 0.0, heading = 0.0, speed = 60.0;
  double clearance = 1e300;
  int step, avoiding_steps = 0;
  for (step = 0; step < 400; ++step) { /* 20 s */
    const double d = hypot(cx - x, cy - y) - radius;
    const double alpha = wrap(atan2(cy - y, cx - x) - heading);
    double heading_command, speed_command;
    if (d < clearance) clearance = d;
    if (d <= 0.0) break;
    if (d < sensor_range && fabs(alpha) < 1.5707963267948966) {
      double in[UAV_AVOIDANCE_N_IN], out[UAV_AVOIDANCE_N_OUT];
      in[UAV_AVOIDANCE_IN_D] = d;
      in[UAV_AVOIDANCE_IN_ALPHA] = alpha;
      uav_avoidance_evaluate(in, out);
      heading_command = heading + out[UAV_AVOIDANCE_OUT_DTHETA];
      speed_command = out[UAV_AVOIDANCE_OUT_V];
      ++avoiding_steps;
    } else {
      heading_command = atan2(-y, 100.0); /* back to the path, 100 ft ahead */
      speed_command = 60.0;
    }
    heading += (heading_command - heading) * dt / tau_heading;
    speed += (speed_command - speed) * dt / tau_speed;
    x += speed * cos(heading) * dt;
    y += speed * sin(heading) * dt;
  }
  printf(
      "avoid_loop: %d steps (%d avoiding), minimum clearance %.1f ft, at x = %.1f ft "
      "y = %.1f ft\n",
      step, avoiding_steps, clearance, x, y);
  return clearance > 0.0 && x > cx + radius && fabs(y) < 20.0 && avoiding_steps > 0 ? 0 : 1;
}
