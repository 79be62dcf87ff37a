/* What every indisim process on Cyclone DDS needs of the wire protocol (docs/PROTOCOL.md): the
 * run id, the session's partition, the topics with their QoS profiles (config/qos.xml) and the
 * component status. */
#ifndef INDISIM_WIRE_H
#define INDISIM_WIRE_H

#include <stdbool.h>
#include <stdint.h>

#include "ComponentStatus.h"
#include "dds/dds.h"

/* The QoS profiles of config/qos.xml, as far as they concern matching and delivery. */
enum indisim_profile {
  INDISIM_STEP,    /* RELIABLE, VOLATILE, KEEP_ALL */
  INDISIM_CONTROL, /* RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 8 */
  INDISIM_STATUS   /* RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 */
};

/* A run id as `indisim run` prints it: "<session, 8 hex digits>-<run index>". */
struct indisim_run_key {
  uint32_t session;
  uint32_t run;
};
bool indisim_parse_run_id(const char* text, struct indisim_run_key* key);

/* A participant on `domain` with a publisher and a subscriber in the partition of `session`
 * ("indisim-%08x"). Exits with a message when Cyclone refuses. */
struct indisim_participant {
  dds_entity_t participant, publisher, subscriber;
};
void indisim_join_session(struct indisim_participant* p, uint32_t domain, uint32_t session);

/* The topic named `name` of type `descriptor`, and a reader or writer on it with `profile`. */
dds_entity_t indisim_topic(const struct indisim_participant* p,
                           const dds_topic_descriptor_t* descriptor, const char* name);
dds_entity_t indisim_reader(const struct indisim_participant* p, dds_entity_t topic,
                            enum indisim_profile profile);
dds_entity_t indisim_writer(const struct indisim_participant* p, dds_entity_t topic,
                            enum indisim_profile profile);

/* Matched peers of a writer (its readers) or a reader (its writers). */
int32_t indisim_matched_readers(dds_entity_t writer);
int32_t indisim_matched_writers(dds_entity_t reader);

/* Monotonic time, s. */
double indisim_now_s(void);

/* Exits with status 1 and `what` when `result` is a Cyclone error code. */
void indisim_check(dds_return_t result, const char* what);

#endif
