/* The interop peer on Eclipse Cyclone DDS: its types come from idlc and its
 * own IDL (ros2_msgs.idl). For each of the ROS 2 messages the driver speaks,
 * it writes canonical samples (canonical.h) on rt/interop/to_fast/<Name>
 * under rmw's type name, and checks the samples Fast DDS writes on
 * rt/interop/to_cyclone/<Name>. Prints one line per message; exits 0 once
 * every message arrived right (after writing on for a few more seconds, so
 * that its own samples reach the other side), 1 on a wrong value or after
 * the time limit.
 *   ros2_cyclone_peer DOMAIN [SECONDS]
 * Network settings come from CYCLONEDDS_URI (the test keeps it on loopback). */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "canonical.h"
#include "ros2_msgs.h"

typedef builtin_interfaces_msg_Time Time;
typedef std_msgs_msg_Header Header;

static char names[64][32];
static int name_count = 0;
/* A canonical string for seed k: "f<k>"; kept for the program's life. */
static char* text(const char* prefix, int k) {
  char* s = names[name_count++ % 64];
  snprintf(s, sizeof names[0], "%s%d", prefix, k);
  return s;
}

static void fill_time(Time* t, int k) { t->sec = CANON_SEC(k); t->nanosec = CANON_NANOSEC(k); }
static int check_time(const Time* t, int k) { return t->sec == CANON_SEC(k) && t->nanosec == CANON_NANOSEC(k); }
static void fill_header(Header* h, int k) { fill_time(&h->stamp, k); h->frame_id = text("f", k); }
static int check_header(const Header* h, int k) { char s[32]; snprintf(s, sizeof s, "f%d", k); return check_time(&h->stamp, k) && strcmp(h->frame_id, s) == 0; }
static void fill_v3(geometry_msgs_msg_Vector3* v, int k) { v->x = CANON_V3_X(k); v->y = CANON_V3_Y(k); v->z = CANON_V3_Z(k); }
static int check_v3(const geometry_msgs_msg_Vector3* v, int k) { return v->x == CANON_V3_X(k) && v->y == CANON_V3_Y(k) && v->z == CANON_V3_Z(k); }
static void fill_point(geometry_msgs_msg_Point* p, int k) { p->x = CANON_PT_X(k); p->y = CANON_PT_Y(k); p->z = CANON_PT_Z(k); }
static int check_point(const geometry_msgs_msg_Point* p, int k) { return p->x == CANON_PT_X(k) && p->y == CANON_PT_Y(k) && p->z == CANON_PT_Z(k); }
static void fill_quat(geometry_msgs_msg_Quaternion* q, int k) { q->x = CANON_Q_X(k); q->y = CANON_Q_Y(k); q->z = CANON_Q_Z(k); q->w = CANON_Q_W(k); }
static int check_quat(const geometry_msgs_msg_Quaternion* q, int k) { return q->x == CANON_Q_X(k) && q->y == CANON_Q_Y(k) && q->z == CANON_Q_Z(k) && q->w == CANON_Q_W(k); }
static void fill_pose(geometry_msgs_msg_Pose* p, int k) { fill_point(&p->position, k + 1); fill_quat(&p->orientation, k + 2); }
static int check_pose(const geometry_msgs_msg_Pose* p, int k) { return check_point(&p->position, k + 1) && check_quat(&p->orientation, k + 2); }
static void fill_pose_stamped(geometry_msgs_msg_PoseStamped* p, int k) { fill_header(&p->header, k + 3); fill_pose(&p->pose, k + 4); }
static int check_pose_stamped(const geometry_msgs_msg_PoseStamped* p, int k) { return check_header(&p->header, k + 3) && check_pose(&p->pose, k + 4); }
static void fill_pose_cov(geometry_msgs_msg_PoseWithCovariance* p, int k) {
  fill_pose(&p->pose, k + 5);
  for (int i = 0; i < 36; ++i) p->covariance[i] = CANON_POSE_COV(k, i);
}
static int check_pose_cov(const geometry_msgs_msg_PoseWithCovariance* p, int k) {
  for (int i = 0; i < 36; ++i) if (p->covariance[i] != CANON_POSE_COV(k, i)) return 0;
  return check_pose(&p->pose, k + 5);
}
static void fill_twist(geometry_msgs_msg_Twist* t, int k) { fill_v3(&t->linear, k + 6); fill_v3(&t->angular, k + 7); }
static int check_twist(const geometry_msgs_msg_Twist* t, int k) { return check_v3(&t->linear, k + 6) && check_v3(&t->angular, k + 7); }
static void fill_twist_stamped(geometry_msgs_msg_TwistStamped* t, int k) { fill_header(&t->header, k + 8); fill_twist(&t->twist, k + 9); }
static int check_twist_stamped(const geometry_msgs_msg_TwistStamped* t, int k) { return check_header(&t->header, k + 8) && check_twist(&t->twist, k + 9); }
static void fill_twist_cov(geometry_msgs_msg_TwistWithCovariance* t, int k) {
  fill_twist(&t->twist, k + 10);
  for (int i = 0; i < 36; ++i) t->covariance[i] = CANON_TWIST_COV(k, i);
}
static int check_twist_cov(const geometry_msgs_msg_TwistWithCovariance* t, int k) {
  for (int i = 0; i < 36; ++i) if (t->covariance[i] != CANON_TWIST_COV(k, i)) return 0;
  return check_twist(&t->twist, k + 10);
}
static void fill_odometry(nav_msgs_msg_Odometry* o, int k) {
  fill_header(&o->header, k + 11);
  o->child_frame_id = text("c", k);
  fill_pose_cov(&o->pose, k + 12);
  fill_twist_cov(&o->twist, k + 13);
}
static int check_odometry(const nav_msgs_msg_Odometry* o, int k) {
  char s[32];
  snprintf(s, sizeof s, "c%d", k);
  return check_header(&o->header, k + 11) && strcmp(o->child_frame_id, s) == 0 && check_pose_cov(&o->pose, k + 12) &&
         check_twist_cov(&o->twist, k + 13);
}
static geometry_msgs_msg_PoseStamped path_poses[CANON_PATH_POSES];
static void fill_path(nav_msgs_msg_Path* p, int k) {
  fill_header(&p->header, k + 14);
  for (int j = 0; j < CANON_PATH_POSES; ++j) fill_pose_stamped(&path_poses[j], k + 15 + j);
  p->poses._buffer = path_poses;
  p->poses._length = p->poses._maximum = CANON_PATH_POSES;
  p->poses._release = false;
}
static int check_path(const nav_msgs_msg_Path* p, int k) {
  if (!check_header(&p->header, k + 14) || p->poses._length != CANON_PATH_POSES) return 0;
  for (int j = 0; j < CANON_PATH_POSES; ++j) if (!check_pose_stamped(&p->poses._buffer[j], k + 15 + j)) return 0;
  return 1;
}
static float ranges[CANON_RANGES], intensities[CANON_INTENSITIES];
static void fill_scan(sensor_msgs_msg_LaserScan* s, int k) {
  fill_header(&s->header, k + 16);
  s->angle_min = CANON_SCAN_ANGLE_MIN(k);
  s->angle_max = CANON_SCAN_ANGLE_MAX(k);
  s->angle_increment = CANON_SCAN_INCREMENT(k);
  s->time_increment = CANON_SCAN_TIME_INCREMENT(k);
  s->scan_time = CANON_SCAN_TIME(k);
  s->range_min = CANON_SCAN_RANGE_MIN(k);
  s->range_max = CANON_SCAN_RANGE_MAX(k);
  for (int j = 0; j < CANON_RANGES; ++j) ranges[j] = CANON_RANGE(k, j);
  for (int j = 0; j < CANON_INTENSITIES; ++j) intensities[j] = CANON_INTENSITY(k, j);
  s->ranges._buffer = ranges;
  s->ranges._length = s->ranges._maximum = CANON_RANGES;
  s->ranges._release = false;
  s->intensities._buffer = intensities;
  s->intensities._length = s->intensities._maximum = CANON_INTENSITIES;
  s->intensities._release = false;
}
static int check_scan(const sensor_msgs_msg_LaserScan* s, int k) {
  if (!check_header(&s->header, k + 16) || s->angle_min != CANON_SCAN_ANGLE_MIN(k) || s->angle_max != CANON_SCAN_ANGLE_MAX(k) ||
      s->angle_increment != CANON_SCAN_INCREMENT(k) || s->time_increment != CANON_SCAN_TIME_INCREMENT(k) ||
      s->scan_time != CANON_SCAN_TIME(k) || s->range_min != CANON_SCAN_RANGE_MIN(k) || s->range_max != CANON_SCAN_RANGE_MAX(k) ||
      s->ranges._length != CANON_RANGES || s->intensities._length != CANON_INTENSITIES)
    return 0;
  for (int j = 0; j < CANON_RANGES; ++j) if (s->ranges._buffer[j] != CANON_RANGE(k, j)) return 0;
  for (int j = 0; j < CANON_INTENSITIES; ++j) if (s->intensities._buffer[j] != CANON_INTENSITY(k, j)) return 0;
  return 1;
}
static void fill_string(std_msgs_msg_String* s, int k) { s->data = text("home-", k); }
static int check_string(const std_msgs_msg_String* s, int k) { char t[32]; snprintf(t, sizeof t, "home-%d", k); return strcmp(s->data, t) == 0; }
static void fill_clock(rosgraph_msgs_msg_Clock* c, int k) { fill_time(&c->clock_, k + 17); }
static int check_clock(const rosgraph_msgs_msg_Clock* c, int k) { return check_time(&c->clock_, k + 17); }

typedef void (*fill_fn)(void*, int);
typedef int (*check_fn)(const void*, int);
struct message {
  const char* name;                /* the topic's last part */
  const char* dds_type;            /* rmw's type name */
  const dds_topic_descriptor_t* desc;
  size_t size;
  fill_fn fill;
  check_fn check;
};
#define MESSAGE(name, pkg, cname, f, c) \
  { name, pkg "::msg::dds_::" name "_", &cname##_desc, sizeof(cname), (fill_fn)f, (check_fn)c }
/* The order is the seed's index: the same in test_ros2_interop.cpp. */
static const struct message messages[CANON_TYPES] = {
    MESSAGE("Time", "builtin_interfaces", builtin_interfaces_msg_Time, fill_time, check_time),
    MESSAGE("Header", "std_msgs", std_msgs_msg_Header, fill_header, check_header),
    MESSAGE("String", "std_msgs", std_msgs_msg_String, fill_string, check_string),
    MESSAGE("Vector3", "geometry_msgs", geometry_msgs_msg_Vector3, fill_v3, check_v3),
    MESSAGE("Point", "geometry_msgs", geometry_msgs_msg_Point, fill_point, check_point),
    MESSAGE("Quaternion", "geometry_msgs", geometry_msgs_msg_Quaternion, fill_quat, check_quat),
    MESSAGE("Pose", "geometry_msgs", geometry_msgs_msg_Pose, fill_pose, check_pose),
    MESSAGE("PoseStamped", "geometry_msgs", geometry_msgs_msg_PoseStamped, fill_pose_stamped, check_pose_stamped),
    MESSAGE("PoseWithCovariance", "geometry_msgs", geometry_msgs_msg_PoseWithCovariance, fill_pose_cov, check_pose_cov),
    MESSAGE("Twist", "geometry_msgs", geometry_msgs_msg_Twist, fill_twist, check_twist),
    MESSAGE("TwistStamped", "geometry_msgs", geometry_msgs_msg_TwistStamped, fill_twist_stamped, check_twist_stamped),
    MESSAGE("TwistWithCovariance", "geometry_msgs", geometry_msgs_msg_TwistWithCovariance, fill_twist_cov, check_twist_cov),
    MESSAGE("Odometry", "nav_msgs", nav_msgs_msg_Odometry, fill_odometry, check_odometry),
    MESSAGE("Path", "nav_msgs", nav_msgs_msg_Path, fill_path, check_path),
    MESSAGE("LaserScan", "sensor_msgs", sensor_msgs_msg_LaserScan, fill_scan, check_scan),
    MESSAGE("Clock", "rosgraph_msgs", rosgraph_msgs_msg_Clock, fill_clock, check_clock),
};

static double seconds_now(void) { return 1e-9 * (double)dds_time(); }

int main(int argc, char** argv) {
  if (argc < 2) {
    fprintf(stderr, "usage: ros2_cyclone_peer DOMAIN [SECONDS]\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const double limit = argc > 2 ? atof(argv[2]) : 60.0;
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cannot create a participant: %s\n", dds_strretcode(participant));
    return 1;
  }
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  static dds_topic_descriptor_t renamed[CANON_TYPES];
  dds_entity_t readers[CANON_TYPES], writers[CANON_TYPES];
  int verdict[CANON_TYPES] = {0};   /* 0 not yet, 1 right, -1 wrong */
  for (int i = 0; i < CANON_TYPES; ++i) {
    /* rmw's type name, and no XTypes information (rmw_fastrtps sends none). */
    memcpy(&renamed[i], messages[i].desc, sizeof renamed[i]);
    *(const char**)&renamed[i].m_typename = messages[i].dds_type;
    *(uint32_t*)&renamed[i].m_flagset &= ~(uint32_t)DDS_TOPIC_XTYPES_METADATA;
    char in_name[96], out_name[96];
    snprintf(in_name, sizeof in_name, "rt/interop/to_cyclone/%s", messages[i].name);
    snprintf(out_name, sizeof out_name, "rt/interop/to_fast/%s", messages[i].name);
    const dds_entity_t in_topic = dds_create_topic(participant, &renamed[i], in_name, NULL, NULL);
    const dds_entity_t out_topic = dds_create_topic(participant, &renamed[i], out_name, NULL, NULL);
    if (in_topic < 0 || out_topic < 0) {
      fprintf(stderr, "cannot create the topics of %s\n", messages[i].name);
      return 1;
    }
    readers[i] = dds_create_reader(participant, in_topic, qos, NULL);
    writers[i] = dds_create_writer(participant, out_topic, qos, NULL);
    if (readers[i] < 0 || writers[i] < 0) {
      fprintf(stderr, "cannot create the endpoints of %s\n", messages[i].name);
      return 1;
    }
  }
  dds_delete_qos(qos);
  const double start = seconds_now();
  double all_right_at = -1.0;
  int failed = 0;
  while (seconds_now() - start < limit) {
    int right = 0;
    for (int i = 0; i < CANON_TYPES; ++i) {
      void* sample = calloc(1, messages[i].size);
      messages[i].fill(sample, 100 * i + 50);
      dds_write(writers[i], sample);
      free(sample);
      void* buffer[1] = {NULL};
      dds_sample_info_t info[1];
      const dds_return_t n = dds_take(readers[i], buffer, info, 1, 1);
      if (n > 0 && info[0].valid_data && verdict[i] == 0) {
        verdict[i] = messages[i].check(buffer[0], 100 * i) ? 1 : -1;
        printf("%s %s\n", verdict[i] > 0 ? "right" : "WRONG", messages[i].name);
        fflush(stdout);
        if (verdict[i] < 0) failed = 1;
      }
      if (n > 0) dds_return_loan(readers[i], buffer, n);
      right += verdict[i] > 0;
    }
    if (failed) break;
    if (right == CANON_TYPES && all_right_at < 0.0) all_right_at = seconds_now();
    if (all_right_at >= 0.0 && seconds_now() - all_right_at > 3.0) break;
    dds_sleepfor(DDS_MSECS(100));
  }
  dds_delete(participant);
  int right = 0;
  for (int i = 0; i < CANON_TYPES; ++i) right += verdict[i] > 0;
  printf("%d of %d messages right\n", right, CANON_TYPES);
  return right == CANON_TYPES ? 0 : 1;
}
