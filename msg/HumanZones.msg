# Fused perception of one sensor frame (published on `human_zones`).
Header header             # stamp of the sensor frame; frame_id: base_link
uint32 sensor_seq         # MCU frame sequence number it was computed from
bool trusted              # false: sensors stale or invalid, zones are UNKNOWN; stop
ZoneState[] zones
bool human_detected       # nearest zone decided HUMAN
float64 human_range_m
float64 human_bearing_rad
bool obstacle_detected    # nearest occupied zone not decided HUMAN
float64 obstacle_range_m
float64 obstacle_bearing_rad
