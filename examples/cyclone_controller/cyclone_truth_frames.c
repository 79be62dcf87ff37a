/* Prints the truth frames of a running run as one YAML document per frame entry, values with 17
 * significant digits (the exact doubles), then exits:
 *
 *   cyclone_truth_frames --run RUN [--count N] [--domain D] [--timeout S]
 *
 * Exit status: 0 after N entries, 1 when none came within S seconds (default 10), 2 for bad
 * usage. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "TruthFrames.h"
#include "indisim_wire.h"

enum { kMaxSamples = 16 };

static void usage(void) {
  fprintf(stderr, "usage: cyclone_truth_frames --run RUN [--count N] [--domain D] [--timeout S]\n");
  exit(2);
}

static void print_entry(const TruthFrame* frame) {
  printf("---\nrun: %u\nstep: %lld\nt_sample_ns: %lld\nsignal_count: %u\ntimes_ns: [", frame->run,
         (long long)frame->step, (long long)frame->t_sample_ns, frame->signal_count);
  for (uint32_t i = 0; i < frame->times_ns._length; ++i)
    printf("%s%lld", i ? ", " : "", (long long)frame->times_ns._buffer[i]);
  printf("]\nvalues: [");
  for (uint32_t i = 0; i < frame->values._length; ++i)
    printf("%s%.17g", i ? ", " : "", frame->values._buffer[i]);
  printf("]\napplied_command: [");
  for (uint32_t i = 0; i < frame->applied_command._length; ++i)
    printf("%s%.17g", i ? ", " : "", frame->applied_command._buffer[i]);
  printf("]\ncrashed: %s\n", frame->crashed ? "true" : "false");
}

int main(int argc, char** argv) {
  struct indisim_run_key key = {0, 0};
  bool have_run = false;
  long count = 5;
  uint32_t domain = 0;
  double timeout_s = 10;
  for (int i = 1; i < argc; ++i) {
    if (i + 1 >= argc) usage();
    if (strcmp(argv[i], "--run") == 0)
      have_run = indisim_parse_run_id(argv[++i], &key);
    else if (strcmp(argv[i], "--count") == 0)
      count = strtol(argv[++i], NULL, 10);
    else if (strcmp(argv[i], "--domain") == 0)
      domain = (uint32_t)strtoul(argv[++i], NULL, 10);
    else if (strcmp(argv[i], "--timeout") == 0)
      timeout_s = strtod(argv[++i], NULL);
    else
      usage();
  }
  if (!have_run || count < 1) usage();

  struct indisim_participant p;
  indisim_join_session(&p, domain, key.session);
  const dds_entity_t reader =
      indisim_reader(&p, indisim_topic(&p, &TruthFrames_desc, "truth_frames"), INDISIM_STEP);
  const dds_entity_t waitset = dds_create_waitset(p.participant);
  const dds_entity_t readable = dds_create_readcondition(reader, DDS_ANY_STATE);
  indisim_check(dds_waitset_attach(waitset, readable, 0), "waitset");

  long printed = 0;
  const double deadline = indisim_now_s() + timeout_s;
  while (printed < count && indisim_now_s() < deadline) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(100));
    void* samples[kMaxSamples] = {NULL};
    dds_sample_info_t infos[kMaxSamples];
    const dds_return_t n = dds_take(reader, samples, infos, kMaxSamples, kMaxSamples);
    indisim_check(n, "take truth_frames");
    for (dds_return_t s = 0; s < n; ++s) {
      if (!infos[s].valid_data) continue;
      const TruthFrames* frames = samples[s];
      for (uint32_t e = 0; e < frames->entries._length && printed < count; ++e) {
        if (frames->entries._buffer[e].run != key.run) continue;
        print_entry(&frames->entries._buffer[e]);
        ++printed;
      }
    }
    if (n > 0) dds_return_loan(reader, samples, n);
  }
  fflush(stdout);
  dds_delete(p.participant);
  if (printed < count) {
    fprintf(stderr, "cyclone_truth_frames: %ld of %ld truth frames of run %08x-%u within %g s\n",
            printed, count, (unsigned)key.session, (unsigned)key.run, timeout_s);
    return 1;
  }
  return 0;
}
