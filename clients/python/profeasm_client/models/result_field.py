from enum import StrEnum

class ResultField(StrEnum):
    CALIBRATED = "calibrated"
    FALLS = "falls"
    FALL_AXIS = "fall_axis"
    FALL_TIME_INTERVAL_S = "fall_time_interval_s"
    FIRST_FALL_TIME_S = "first_fall_time_s"
    FIRST_UNSAFE_SEGMENT = "first_unsafe_segment"
    MARGIN_RAD = "margin_rad"
    PEAK_ABS_ANGLE = "peak_abs_angle"
    PREDICTED = "predicted"
    PREDICTED_X = "predicted_x"
    P_FALL = "p_fall"
    SEQUENCE = "sequence"
    STITCHED = "stitched"
    STITCHED_X = "stitched_x"
    UNSURE = "unsure"

    def __str__(self) -> str:
        return str(self.value)
