# PIR readings of one sensor frame (published on `pir`).
Header header             # frame_id: base_link
uint32 seq                # MCU frame sequence number
string[] frame_ids        # tf frame of each PIR, e.g. pir_0
bool[] triggered          # true while the PIR reports motion
