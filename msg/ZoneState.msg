# Fusion result for one zone, geometry in the frame of the enclosing HumanZones header.
# float64 throughout: the controller must see exactly what fusion computed (an
# in-process run and a full-stack run then take the same decisions).
float64 bearing_min_rad   # angular extent, counter-clockwise from bearing_min to bearing_max [rad]
float64 bearing_max_rad
float64 range_min_m       # radial extent from the base frame origin [m]
float64 range_max_m
float64 m_human           # masses of the focal sets over {human, object, free}
float64 m_object
float64 m_free
float64 m_occupied        # {human, object}
float64 m_not_human       # {object, free}
float64 m_human_or_free   # {human, free}
float64 m_unknown         # the whole frame {human, object, free}: ignorance
float64 belief_human      # Bel({human})
float64 plausibility_human # Pl({human})
float64 p_human           # pignistic probability of a human, compared with the threshold
float64 conflict          # Dempster conflict K of this frame's combination
float64 range_m           # nearest echo in the zone [m], +inf = none
float64 bearing_rad       # bearing of that echo [rad]
uint8 decision            # FREE / OBJECT / HUMAN / UNKNOWN
bool still_person         # HUMAN because the echo is where a person stopped (silent PIRs)
bool planar               # the echo is on one straight line with its neighbours' (a wall)
bool arrived              # the echo's place was seen free before (it came there: not a wall)

uint8 FREE=0
uint8 OBJECT=1
uint8 HUMAN=2
uint8 UNKNOWN=3
