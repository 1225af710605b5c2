/* The canonical value of every field of every exchanged message, as a
 * function of a seed k: both peers (Fast DDS in C++, Cyclone DDS in C) fill
 * and check samples with these formulas, each through its own generated
 * types, so a field out of place on the wire shows as a wrong value.
 * Values are exact in binary (multiples of 1/8), so equality is exact. */
#ifndef LOST_INTEROP_CANONICAL_H
#define LOST_INTEROP_CANONICAL_H
#define CANON_SEC(k) (1000 + (k))
#define CANON_NANOSEC(k) (500000000u + (unsigned)(k))
#define CANON_V3_X(k) ((k) + 0.25)
#define CANON_V3_Y(k) (-((k) + 0.5))
#define CANON_V3_Z(k) ((k) + 0.75)
#define CANON_PT_X(k) ((k) + 0.125)
#define CANON_PT_Y(k) ((k) + 0.375)
#define CANON_PT_Z(k) (-((k) + 0.625))
#define CANON_Q_X(k) ((k) * 0.5)
#define CANON_Q_Y(k) ((k) * 0.25)
#define CANON_Q_Z(k) (-(k) * 0.125)
#define CANON_Q_W(k) ((k) + 1.0)
#define CANON_POSE_COV(k, i) ((k) + (i) * 0.5)
#define CANON_TWIST_COV(k, i) (-(k) - (i) * 0.25)
#define CANON_PATH_POSES 3
#define CANON_RANGES 7
#define CANON_RANGE(k, j) ((float)((k) + (j) * 0.5))
#define CANON_INTENSITIES 2
#define CANON_INTENSITY(k, j) ((float)(100 + (k) + (j)))
#define CANON_SCAN_ANGLE_MIN(k) ((float)(-((k) + 0.5)))
#define CANON_SCAN_ANGLE_MAX(k) ((float)((k) + 0.25))
#define CANON_SCAN_INCREMENT(k) ((float)((k) * 0.0625))
#define CANON_SCAN_TIME_INCREMENT(k) ((float)((k) * 0.125))
#define CANON_SCAN_TIME(k) ((float)((k) + 0.375))
#define CANON_SCAN_RANGE_MIN(k) ((float)((k) * 0.015625))
#define CANON_SCAN_RANGE_MAX(k) ((float)((k) + 30.0))
/* Topics: "rt/interop/to_cyclone/<Name>" (Fast DDS writes, seed = 100 x index)
 * and "rt/interop/to_fast/<Name>" (Cyclone writes, seed = 100 x index + 50). */
#define CANON_TYPES 16
#endif
