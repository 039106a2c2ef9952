/* Cyclone DDS side of the interop test: reads flisp::msg::Imu and
 * flisp::msg::PointCloud samples published by Fast DDS, with C types generated
 * by Cyclone's idlc from the same idl/ files, and checks every field.
 *
 * Usage: interop_cyclone_reader IMU_TYPE_NAME CLOUD_TYPE_NAME
 *   The type names are the DDS names our Fast DDS writers register
 *   ("flisp::msg::Imu#<hash>"); the topics use them instead of idlc's plain
 *   IDL names so that the two sides match.
 * Configuration (interfaces, peers) comes from CYCLONEDDS_URI.
 * Prints INTEROP_READY once both readers are matched with a writer, then a
 * summary; exits 0 when all samples arrived intact, 1 otherwise. */
#include <stdbool.h>
#include <stdio.h>
#include <string.h>

#include "dds/dds.h"
#include "imu.h"
#include "point_cloud.h"
#include "tests/interop/interop_samples.h"

/* Deadlines for discovery and for all data to arrive [ns]. */
#define MATCH_TIMEOUT DDS_SECS(60)
#define DATA_TIMEOUT DDS_SECS(60)
#define MAX_SAMPLES_PER_TAKE 16

static unsigned errors = 0;

static void mismatch(const char* what, uint32_t seq, const char* field, double got, double want) {
  if (errors++ < 20) {
    fprintf(stderr, "%s seq %u: %s is %.17g, expected %.17g\n", what, seq, field, got, want);
  }
}

static void check_number(const char* what, uint32_t seq, const char* field, double got,
                         double want) {
  if (got != want) mismatch(what, seq, field, got, want);
}

static void check_text(const char* what, uint32_t seq, const char* field, const char* got,
                       const char* want) {
  if (got == NULL || strcmp(got, want) != 0) {
    if (errors++ < 20) {
      fprintf(stderr, "%s seq %u: %s is '%s', expected '%s'\n", what, seq, field,
              got ? got : "(null)", want);
    }
  }
}

static void check_header(const char* what, const flisp_msg_Header* header, const char* frame) {
  const uint32_t seq = header->seq;
  check_number(what, seq, "header.stamp.sec", header->stamp.sec, interop_stamp_sec(seq));
  check_number(what, seq, "header.stamp.nanosec", header->stamp.nanosec,
               interop_stamp_nanosec(seq));
  check_text(what, seq, "header.frame_id", header->frame_id, frame);
}

static void check_imu(const flisp_msg_Imu* imu) {
  const uint32_t s = imu->header.seq;
  check_header("imu", &imu->header, "imu_link");
  check_number("imu", s, "orientation.x", imu->orientation.x, interop_imu_value(s, 0, 0));
  check_number("imu", s, "orientation.y", imu->orientation.y, interop_imu_value(s, 0, 1));
  check_number("imu", s, "orientation.z", imu->orientation.z, interop_imu_value(s, 0, 2));
  check_number("imu", s, "orientation.w", imu->orientation.w, interop_imu_value(s, 0, 3));
  check_number("imu", s, "angular_velocity.x", imu->angular_velocity.x, interop_imu_value(s, 2, 0));
  check_number("imu", s, "angular_velocity.y", imu->angular_velocity.y, interop_imu_value(s, 2, 1));
  check_number("imu", s, "angular_velocity.z", imu->angular_velocity.z, interop_imu_value(s, 2, 2));
  check_number("imu", s, "linear_acceleration.x", imu->linear_acceleration.x,
               interop_imu_value(s, 4, 0));
  check_number("imu", s, "linear_acceleration.y", imu->linear_acceleration.y,
               interop_imu_value(s, 4, 1));
  check_number("imu", s, "linear_acceleration.z", imu->linear_acceleration.z,
               interop_imu_value(s, 4, 2));
  char name[64];
  for (unsigned i = 0; i < 9; ++i) {
    snprintf(name, sizeof name, "orientation_covariance[%u]", i);
    check_number("imu", s, name, imu->orientation_covariance[i], interop_imu_value(s, 1, i));
    snprintf(name, sizeof name, "angular_velocity_covariance[%u]", i);
    check_number("imu", s, name, imu->angular_velocity_covariance[i], interop_imu_value(s, 3, i));
    snprintf(name, sizeof name, "linear_acceleration_covariance[%u]", i);
    check_number("imu", s, name, imu->linear_acceleration_covariance[i],
                 interop_imu_value(s, 5, i));
  }
}

static void check_cloud(const flisp_msg_PointCloud* cloud) {
  const uint32_t s = cloud->header.seq;
  check_header("cloud", &cloud->header, "os_lidar");
  check_number("cloud", s, "height", cloud->height, INTEROP_CLOUD_HEIGHT);
  check_number("cloud", s, "width", cloud->width, INTEROP_CLOUD_WIDTH);
  check_number("cloud", s, "is_bigendian", cloud->is_bigendian, 0);
  check_number("cloud", s, "point_step", cloud->point_step, INTEROP_CLOUD_POINT_STEP);
  check_number("cloud", s, "row_step", cloud->row_step,
               INTEROP_CLOUD_POINT_STEP * INTEROP_CLOUD_WIDTH);
  check_number("cloud", s, "is_dense", cloud->is_dense, s % 2 == 0);
  check_number("cloud", s, "fields length", cloud->fields._length, INTEROP_CLOUD_FIELD_COUNT);
  char name[64];
  for (uint32_t i = 0; i < cloud->fields._length && i < INTEROP_CLOUD_FIELD_COUNT; ++i) {
    const flisp_msg_PointField* field = &cloud->fields._buffer[i];
    snprintf(name, sizeof name, "fields[%u].name", i);
    check_text("cloud", s, name, field->name, interop_field_name(i));
    snprintf(name, sizeof name, "fields[%u].offset", i);
    check_number("cloud", s, name, field->offset, 4.0 * i);
    snprintf(name, sizeof name, "fields[%u].datatype", i);
    check_number("cloud", s, name, field->datatype, flisp_msg_POINT_FIELD_FLOAT32);
    snprintf(name, sizeof name, "fields[%u].count", i);
    check_number("cloud", s, name, field->count, 1);
  }
  check_number("cloud", s, "data length", cloud->data._length, INTEROP_CLOUD_BYTES);
  if (cloud->data._length == INTEROP_CLOUD_BYTES) {
    for (uint32_t i = 0; i < INTEROP_CLOUD_BYTES; ++i) {
      if (cloud->data._buffer[i] != interop_cloud_byte(s, i)) {
        snprintf(name, sizeof name, "data[%u] (first wrong byte)", i);
        mismatch("cloud", s, name, cloud->data._buffer[i], interop_cloud_byte(s, i));
        break;
      }
    }
  }
}

/* The generated descriptor under another type name (all members are const, so
 * the copy is made by initialisation). */
static dds_topic_descriptor_t renamed(const dds_topic_descriptor_t* d, const char* type_name) {
  dds_topic_descriptor_t copy = {.m_size = d->m_size,
                                 .m_align = d->m_align,
                                 .m_flagset = d->m_flagset,
                                 .m_nkeys = d->m_nkeys,
                                 .m_typename = type_name,
                                 .m_keys = d->m_keys,
                                 .m_nops = d->m_nops,
                                 .m_ops = d->m_ops,
                                 .m_meta = d->m_meta,
                                 .type_information = d->type_information,
                                 .type_mapping = d->type_mapping,
                                 .restrict_data_representation = d->restrict_data_representation};
  return copy;
}

static bool matched(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  return dds_get_subscription_matched_status(reader, &status) == DDS_RETCODE_OK &&
         status.current_count > 0;
}

static dds_entity_t make_reader(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                                const char* topic_name) {
  const dds_entity_t topic = dds_create_topic(participant, desc, topic_name, NULL, NULL);
  if (topic < 0) {
    fprintf(stderr, "dds_create_topic(%s): %s\n", topic_name, dds_strretcode(topic));
    return topic;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  /* TRANSIENT_LOCAL: a VOLATILE Cyclone reader starts at the first heartbeat it
   * gets from a writer and drops samples written before it, even after both
   * sides matched (seen with the first 1 MiB cloud). */
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) {
    fprintf(stderr, "dds_create_reader(%s): %s\n", topic_name, dds_strretcode(reader));
  }
  return reader;
}

/* Takes what is available; checks each sample and counts distinct seqs. */
static void take_all(dds_entity_t reader, bool is_cloud, bool* seen, unsigned count,
                     unsigned* received) {
  void* samples[MAX_SAMPLES_PER_TAKE] = {NULL};
  dds_sample_info_t infos[MAX_SAMPLES_PER_TAKE];
  const dds_return_t n = dds_take(reader, samples, infos, MAX_SAMPLES_PER_TAKE,
                                  MAX_SAMPLES_PER_TAKE);
  if (n < 0) {
    fprintf(stderr, "dds_take: %s\n", dds_strretcode(n));
    ++errors;
    return;
  }
  for (dds_return_t i = 0; i < n; ++i) {
    if (!infos[i].valid_data) continue;
    const uint32_t seq = is_cloud ? ((const flisp_msg_PointCloud*)samples[i])->header.seq
                                  : ((const flisp_msg_Imu*)samples[i])->header.seq;
    if (is_cloud) {
      check_cloud((const flisp_msg_PointCloud*)samples[i]);
    } else {
      check_imu((const flisp_msg_Imu*)samples[i]);
    }
    if (seq >= count) {
      fprintf(stderr, "%s: unexpected seq %u\n", is_cloud ? "cloud" : "imu", seq);
      ++errors;
    } else if (!seen[seq]) {
      seen[seq] = true;
      ++*received;
    }
  }
  dds_return_loan(reader, samples, n);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: %s IMU_TYPE_NAME CLOUD_TYPE_NAME\n", argv[0]);
    return 2;
  }
  const dds_topic_descriptor_t imu_desc = renamed(&flisp_msg_Imu_desc, argv[1]);
  const dds_topic_descriptor_t cloud_desc = renamed(&flisp_msg_PointCloud_desc, argv[2]);

  const dds_entity_t participant = dds_create_participant(INTEROP_DOMAIN_ID, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "dds_create_participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  const dds_entity_t imu_reader = make_reader(participant, &imu_desc, INTEROP_IMU_TOPIC);
  const dds_entity_t cloud_reader = make_reader(participant, &cloud_desc, INTEROP_CLOUD_TOPIC);
  if (imu_reader < 0 || cloud_reader < 0) {
    dds_delete(participant);
    return 1;
  }

  const dds_entity_t waitset = dds_create_waitset(participant);
  const uint32_t mask = DDS_SUBSCRIPTION_MATCHED_STATUS | DDS_DATA_AVAILABLE_STATUS;
  dds_set_status_mask(imu_reader, mask);
  dds_set_status_mask(cloud_reader, mask);
  dds_waitset_attach(waitset, imu_reader, imu_reader);
  dds_waitset_attach(waitset, cloud_reader, cloud_reader);

  const dds_time_t match_deadline = dds_time() + MATCH_TIMEOUT;
  while (!(matched(imu_reader) && matched(cloud_reader)) && dds_time() < match_deadline) {
    dds_waitset_wait_until(waitset, NULL, 0, match_deadline);
  }
  if (!(matched(imu_reader) && matched(cloud_reader))) {
    fprintf(stderr, "no Fast DDS writer matched within %d s (imu %s, cloud %s)\n",
            (int)(MATCH_TIMEOUT / DDS_NSECS_IN_SEC), matched(imu_reader) ? "matched" : "not matched",
            matched(cloud_reader) ? "matched" : "not matched");
    dds_delete(participant);
    return 1;
  }
  printf("INTEROP_READY\n");
  fflush(stdout);

  bool imu_seen[INTEROP_IMU_COUNT] = {false};
  bool cloud_seen[INTEROP_CLOUD_COUNT] = {false};
  unsigned imu_received = 0;
  unsigned cloud_received = 0;
  const dds_time_t data_deadline = dds_time() + DATA_TIMEOUT;
  while ((imu_received < INTEROP_IMU_COUNT || cloud_received < INTEROP_CLOUD_COUNT) &&
         dds_time() < data_deadline) {
    dds_waitset_wait_until(waitset, NULL, 0, data_deadline);
    take_all(imu_reader, false, imu_seen, INTEROP_IMU_COUNT, &imu_received);
    take_all(cloud_reader, true, cloud_seen, INTEROP_CLOUD_COUNT, &cloud_received);
  }
  printf("imu received %u/%u, cloud received %u/%u, %u field errors\n", imu_received,
         INTEROP_IMU_COUNT, cloud_received, INTEROP_CLOUD_COUNT, errors);
  const bool ok =
      imu_received == INTEROP_IMU_COUNT && cloud_received == INTEROP_CLOUD_COUNT && errors == 0;
  printf("%s\n", ok ? "INTEROP_PASS" : "INTEROP_FAIL");
  fflush(stdout);
  dds_delete(participant);
  return ok ? 0 : 1;
}
