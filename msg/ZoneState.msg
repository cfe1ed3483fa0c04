# Fusion result for one zone, geometry in the frame of the enclosing HumanZones header.
float32 bearing_min_rad   # angular extent, counter-clockwise from bearing_min to bearing_max [rad]
float32 bearing_max_rad
float32 range_min_m       # radial extent from the base frame origin [m]
float32 range_max_m
float32 m_human           # masses of the focal sets over {human, object, free}
float32 m_object
float32 m_free
float32 m_occupied        # {human, object}
float32 m_not_human       # {object, free}
float32 m_human_or_free   # {human, free}
float32 m_unknown         # the whole frame {human, object, free}: ignorance
float32 belief_human      # Bel({human})
float32 plausibility_human # Pl({human})
float32 p_human           # pignistic probability of a human, compared with the threshold
float32 conflict          # Dempster conflict K of this frame's combination
float32 range_m           # nearest echo in the zone [m], +inf = none
float32 bearing_rad       # bearing of that echo [rad]
uint8 decision            # FREE / OBJECT / HUMAN / UNKNOWN

uint8 FREE=0
uint8 OBJECT=1
uint8 HUMAN=2
uint8 UNKNOWN=3
