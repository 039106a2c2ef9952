/* The field values of the interop test's samples, shared by the Fast DDS writer
 * (C++) and the Cyclone DDS reader (C) so both sides agree on what is sent.
 * Every value is a function of the sample's sequence number. */
#ifndef FLISP_TESTS_INTEROP_INTEROP_SAMPLES_H
#define FLISP_TESTS_INTEROP_INTEROP_SAMPLES_H

#include <stdint.h>

#define INTEROP_DOMAIN_ID 201
#define INTEROP_IMU_TOPIC "interop/imu"
#define INTEROP_CLOUD_TOPIC "interop/points"
#define INTEROP_IMU_COUNT 10u
#define INTEROP_CLOUD_COUNT 3u

/* An organized 64 x 1024 cloud of (x, y, z, intensity) float32 points: 1 MiB. */
#define INTEROP_CLOUD_HEIGHT 64u
#define INTEROP_CLOUD_WIDTH 1024u
#define INTEROP_CLOUD_POINT_STEP 16u
#define INTEROP_CLOUD_FIELD_COUNT 4u
#define INTEROP_CLOUD_BYTES (INTEROP_CLOUD_HEIGHT * INTEROP_CLOUD_WIDTH * INTEROP_CLOUD_POINT_STEP)

static inline int32_t interop_stamp_sec(uint32_t seq) { return 1700000000 + (int32_t)seq; }
static inline uint32_t interop_stamp_nanosec(uint32_t seq) { return 1000u * seq + 7u; }

/* Element `index` of IMU vector or matrix number `which` (0..6) of sample `seq`. */
static inline double interop_imu_value(uint32_t seq, unsigned which, unsigned index) {
  return 0.5 * (double)seq + 10.0 * (double)which + 0.125 * (double)index;
}

static inline const char* interop_field_name(unsigned index) {
  static const char* const names[INTEROP_CLOUD_FIELD_COUNT] = {"x", "y", "z", "intensity"};
  return names[index];
}

/* Byte `index` of the point data of cloud `seq`. */
static inline uint8_t interop_cloud_byte(uint32_t seq, uint32_t index) {
  return (uint8_t)((index * 31u + seq * 7u + (index >> 12)) & 0xffu);
}

#endif /* FLISP_TESTS_INTEROP_INTEROP_SAMPLES_H */
