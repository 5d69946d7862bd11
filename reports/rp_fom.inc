/* rp_fom.inc - the figures of merit the reports tabulate and the papers'
 * numbers they set beside them (data, included by rp_report.c). pub and
 * pub2: the first words of the quantity in validation.csv (rotochute
 * validate), matched by rpi_pub_match; NULL: the papers give none. */
static const fom_row fom_rows[] = {
    {"launch_pitch_deg", "launch pitch (deg)", "launch pitch", NULL},
    {"max_altitude_m", "max altitude, gain above launch (m)", "max altitude", NULL},
    {"t_max_altitude_after_on_s", "time of max altitude after power-on (s)",
     "time of max altitude after power-on", NULL},
    {"range_m", "range, launch to rest (m)", "range", NULL},
    {"distance_m", "distance, launch to rest (m)", "distance", NULL},
    {"cross_range_m", "cross range (m)", NULL, NULL},
    {"flight_time_s", "flight time (s)", "flight time", NULL},
    {"min_pitch_powered_deg", "min pitch while powered (deg)", "min pitch while powered", NULL},
    {"max_pitch_deg", "max pitch in flight (deg)", "max pitch in flight", NULL},
    {"max_body_u_mps", "max forward velocity, body u, in flight (m/s)", "max body u", NULL},
    {"max_body_u_powered_mps", "max body u while powered (m/s)", "max body u while powered", NULL},
    {"max_body_u_climbing_mps", "max body u while climbing (m/s)", "max body u while climbing",
     NULL},
    {"min_body_u_mps", "min body u in flight (m/s)", "min body u", NULL},
    {"min_body_u_powered_mps", "min body u while powered (m/s)", "min body u while powered", NULL},
    {"body_u_touchdown_mps", "body u at touchdown (m/s)", "body u at touchdown", NULL},
    {"max_heading_speed_mps", "max horizontal speed along the heading (m/s)", NULL, NULL},
    {"max_climb_rate_mps", "max climb rate (m/s)", "max climb rate", NULL},
    {"max_climb_rate_powered_mps", "max climb rate while powered (m/s)",
     "max climb rate while powered", "climb-rate plateau while powered"},
    {"touchdown_speed_mps", "touchdown speed (m/s)", "touchdown speed", NULL},
    {"peak_thrust_N", "peak thrust (N)", "peak thrust", NULL},
    {"t_peak_thrust_after_on_s", "time of peak thrust after power-on (s)",
     "time of peak thrust after power-on", NULL},
    {"peak_power_W", "peak power (W)", "peak power", NULL},
    {"charge_mAh", "charge per hop (mAh)", NULL, NULL},
    {"hops_per_battery", "hops per battery", "hops per battery", NULL},
    {"total_range_m", "total range (m)", "total range", NULL},
    {"yaw_change_deg", "yaw change (deg)", NULL, NULL},
};

/* A sequence's table, one row per hop. */
static const fom_row per_hop_rows[] = {
    {"max_altitude_m", "max alt. (m)", "max altitude", NULL},
    {"distance_m", "distance (m)", "distance", NULL},
    {"hops_per_battery", "hops/batt.", "hops per battery", NULL},
    {"total_range_m", "total (m)", "total range", NULL},
    {"launch_pitch_deg", "launch (deg)", NULL, NULL},
    {"yaw_change_deg", "yaw (deg)", NULL, NULL},
};

/* The papers' points on the history panels: the quantity, the one giving
 * its time (or NULL: the model's time of that extreme), the panel, where in
 * time, the condition of the extreme (COND_*), the sign on the panel. */
enum { AT_MAX = 0, AT_MIN, AT_END, AT_TOUCHDOWN, AT_ZERO };
typedef struct pub_mark {
    const char *quantity, *time_quantity;
    int panel, at, cond;
    double sign;
} pub_mark;

static const pub_mark pub_marks[] = {
    {"range", NULL, 0, AT_END, COND_NONE, 1},
    {"max altitude", "time of max altitude after power-on", 1, AT_MAX, COND_NONE, 1},
    {"launch pitch", NULL, 2, AT_ZERO, COND_NONE, 1},
    {"min pitch while powered", NULL, 2, AT_MIN, COND_POWERED, 1},
    {"max pitch in flight", NULL, 2, AT_MAX, COND_NONE, 1},
    {"max body u", NULL, 3, AT_MAX, COND_NONE, 1},
    {"max body u while powered", NULL, 3, AT_MAX, COND_POWERED, 1},
    {"max body u while climbing", NULL, 3, AT_MAX, COND_CLIMBING, 1},
    {"min body u while powered", NULL, 3, AT_MIN, COND_POWERED, 1},
    {"body u at touchdown", NULL, 3, AT_TOUCHDOWN, COND_NONE, 1},
    {"max climb rate", NULL, 4, AT_MAX, COND_NONE, 1},
    {"max climb rate while powered", NULL, 4, AT_MAX, COND_POWERED, 1},
    {"climb-rate plateau while powered", NULL, 4, AT_MAX, COND_POWERED, 1},
    {"touchdown speed", NULL, 4, AT_TOUCHDOWN, COND_NONE, -1},
    {"peak thrust", "time of peak thrust after power-on", 6, AT_MAX, COND_NONE, 1},
    {"peak power", NULL, 7, AT_MAX, COND_NONE, 1},
};
