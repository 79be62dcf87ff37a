#include "indisim_wire.h"

#include <stdio.h>
#include <stdlib.h>
#include <time.h>

bool indisim_parse_run_id(const char* text, struct indisim_run_key* key) {
  unsigned session = 0, run = 0;
  char tail = 0;
  if (sscanf(text, "%8x-%u%c", &session, &run, &tail) != 2 || session == 0) return false;
  key->session = session;
  key->run = run;
  return true;
}

void indisim_check(dds_return_t result, const char* what) {
  if (result < 0) {
    fprintf(stderr, "%s: %s\n", what, dds_strretcode(result));
    exit(1);
  }
}

void indisim_join_session(struct indisim_participant* p, uint32_t domain, uint32_t session) {
  p->participant = dds_create_participant(domain, NULL, NULL);
  indisim_check(p->participant, "cannot create the DDS participant");
  char partition[32];
  snprintf(partition, sizeof partition, "indisim-%08x", (unsigned)session);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_partition1(qos, partition);
  p->publisher = dds_create_publisher(p->participant, qos, NULL);
  indisim_check(p->publisher, "cannot create the DDS publisher");
  p->subscriber = dds_create_subscriber(p->participant, qos, NULL);
  indisim_check(p->subscriber, "cannot create the DDS subscriber");
  dds_delete_qos(qos);
}

dds_entity_t indisim_topic(const struct indisim_participant* p,
                           const dds_topic_descriptor_t* descriptor, const char* name) {
  const dds_entity_t topic = dds_create_topic(p->participant, descriptor, name, NULL, NULL);
  indisim_check(topic, name);
  return topic;
}

static dds_qos_t* profile_qos(enum indisim_profile profile) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  switch (profile) {
    case INDISIM_STEP:
      dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
      dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
      break;
    case INDISIM_CONTROL:
      dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 8);
      break;
    case INDISIM_STATUS:
      dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
      break;
  }
  return qos;
}

static dds_entity_t endpoint(const struct indisim_participant* p, dds_entity_t topic,
                             enum indisim_profile profile, bool reader) {
  dds_qos_t* qos = profile_qos(profile);
  const dds_entity_t entity = reader ? dds_create_reader(p->subscriber, topic, qos, NULL)
                                     : dds_create_writer(p->publisher, topic, qos, NULL);
  dds_delete_qos(qos);
  indisim_check(entity, reader ? "cannot create a DDS reader" : "cannot create a DDS writer");
  return entity;
}

dds_entity_t indisim_reader(const struct indisim_participant* p, dds_entity_t topic,
                            enum indisim_profile profile) {
  return endpoint(p, topic, profile, true);
}

dds_entity_t indisim_writer(const struct indisim_participant* p, dds_entity_t topic,
                            enum indisim_profile profile) {
  return endpoint(p, topic, profile, false);
}

int32_t indisim_matched_readers(dds_entity_t writer) {
  dds_publication_matched_status_t status;
  indisim_check(dds_get_publication_matched_status(writer, &status), "matched readers");
  return (int32_t)status.current_count;
}

int32_t indisim_matched_writers(dds_entity_t reader) {
  dds_subscription_matched_status_t status;
  indisim_check(dds_get_subscription_matched_status(reader, &status), "matched writers");
  return (int32_t)status.current_count;
}

double indisim_now_s(void) {
  struct timespec now;
  clock_gettime(CLOCK_MONOTONIC, &now);
  return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}
