/* A controller for indisim's linear test system in another process and on another DDS
 * implementation: it joins the running run RUN as the standby NAME, shadows it, asks to take over
 * at the simulated time T (a swap) and flies the seed 000 linear INDI law (linear_indi.h) with the
 * gains of the scenario's `controller` block until the run ends. The handshake is the one of
 * docs/PROTOCOL.md:
 *
 *   run_control RUN_CONFIGURE (durable)  -> configure from the run facts; status CONFIGURING
 *   commands writer matched plant and orchestrator, measurement reader matched the sensors
 *                                        -> status READY (the run records the join)
 *   measurement_frames entry of step k   -> actuator_commands entry of step k
 *   every 250 ms                         -> status heartbeat (step, frames_in)
 *   swap_request at T                    -> swap_decision (accepted: the step it takes effect)
 *   run_control RUN_END                  -> status DONE with the counters; exit 0
 *
 *   cyclone_controller --join RUN [--name NAME] [--take-over-at T] [--domain D] [--timeout S]
 *
 * Exit status: 0 when the run ended (1 if the swap was refused), 2 for bad usage, no answer of
 * the run within S seconds (default 10) or a configuration this example does not fly. */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "ActuatorCommands.h"
#include "ComponentStatus.h"
#include "MeasurementFrames.h"
#include "RunControl.h"
#include "SwapDecision.h"
#include "SwapRequest.h"
#include "flat_yaml.h"
#include "indisim_wire.h"
#include "linear_indi.h"

enum { kMaxSamples = 16 };
static const double kHeartbeatPeriodS = 0.25;

struct options {
  struct indisim_run_key key;
  const char* name;
  bool take_over;
  double take_over_at_s;
  uint32_t domain;
  double timeout_s;
};

/* The run as this controller flies it. */
struct flight {
  struct linear_indi law;
  int64_t period_ns;
  size_t x_index, u_index; /* measured signals: the state and the actuator position */
  double reference_offset, reference_initial, reference_value, t_step_s; /* a step reference */
  char block_yaml[512];                                                  /* what the run records */
};

/* What the orchestrator hears of this controller (ComponentStatus). */
struct status {
  dds_entity_t writer;
  ComponentStatus sample;
  char component_name[128];
  double last_published_s;
};

static void usage(void) {
  fprintf(stderr,
          "usage: cyclone_controller --join RUN [--name NAME] [--take-over-at T] [--domain D] "
          "[--timeout S]\n");
  exit(2);
}

static struct options parse_options(int argc, char** argv) {
  struct options o = {.name = "cyclone", .timeout_s = 10};
  bool joined = false;
  for (int i = 1; i < argc; ++i) {
    if (i + 1 >= argc) usage();
    const char* value = argv[++i];
    if (strcmp(argv[i - 1], "--join") == 0)
      joined = indisim_parse_run_id(value, &o.key);
    else if (strcmp(argv[i - 1], "--name") == 0)
      o.name = value;
    else if (strcmp(argv[i - 1], "--take-over-at") == 0) {
      o.take_over = true;
      o.take_over_at_s = strtod(value, NULL);
    } else if (strcmp(argv[i - 1], "--domain") == 0)
      o.domain = (uint32_t)strtoul(value, NULL, 10);
    else if (strcmp(argv[i - 1], "--timeout") == 0)
      o.timeout_s = strtod(value, NULL);
    else
      usage();
  }
  /* The main block's name is the run's own controller; a joining one needs another. */
  if (!joined || strcmp(o.name, "controller") == 0) usage();
  return o;
}

static void publish(struct status* s, ComponentState state, const char* reason) {
  s->sample.state = state;
  s->sample.reason = (char*)reason;
  ++s->sample.heartbeat;
  indisim_check(dds_write(s->writer, &s->sample), "write component_status");
  s->last_published_s = indisim_now_s();
}

static const ConfigBlock* block_of(const RunFacts* facts, const char* path) {
  for (uint32_t i = 0; i < facts->blocks._length; ++i) {
    if (strcmp(facts->blocks._buffer[i].path, path) == 0) return &facts->blocks._buffer[i];
  }
  return NULL;
}

static bool find_signal(const dds_sequence_Signal* signals, const char* a, const char* b,
                        size_t* index) {
  for (uint32_t i = 0; i < signals->_length; ++i) {
    if (strcmp(signals->_buffer[i].name, a) == 0 || strcmp(signals->_buffer[i].name, b) == 0) {
      *index = i;
      return true;
    }
  }
  return false;
}

static bool read_real(const struct flat_yaml* yaml, const char* key, double fallback, double* out,
                      char* error, int size) {
  const char* text = flat_yaml_scalar(yaml, key);
  if (!flat_yaml_has(yaml, key)) {
    *out = fallback;
    return true;
  }
  char* end = NULL;
  if (text != NULL) *out = strtod(text, &end);
  if (text == NULL || end == text || *end != '\0') {
    snprintf(error, (size_t)size, "%s: this example takes a number", key);
    return false;
  }
  return true;
}

static bool read_flag(const struct flat_yaml* yaml, const char* key, bool* out) {
  const char* text = flat_yaml_scalar(yaml, key);
  *out = text != NULL && strcmp(text, "true") == 0;
  return text == NULL || *out || strcmp(text, "false") == 0;
}

/* Builds the flight from the run facts; false with the reason in `error` when this example does
 * not fly the run (another plant, a non-scalar gain, a reference other than a step). */
static bool configure(const RunFacts* facts, struct flight* f, char* error, int size) {
  if (strcmp(facts->plant_model, "linear") != 0) {
    snprintf(error, (size_t)size, "this example flies plant.model linear, not %s",
             facts->plant_model);
    return false;
  }
  if (facts->actuators._length != 1 || !find_signal(&facts->truth, "x", "x1", &f->x_index) ||
      !find_signal(&facts->truth, "u", "u1", &f->u_index)) {
    snprintf(error, (size_t)size, "this example flies one state x and one actuator u");
    return false;
  }
  const ConfigBlock* controller = block_of(facts, "controller");
  const ConfigBlock* reference = block_of(facts, "reference");
  if (controller == NULL || reference == NULL) {
    snprintf(error, (size_t)size, "the run facts lack the controller or reference block");
    return false;
  }
  struct flat_yaml* gains = flat_yaml_parse(controller->yaml, error, size);
  struct flat_yaml* shape = flat_yaml_parse(reference->yaml, error, size);
  bool ok = gains != NULL && shape != NULL;
  struct linear_indi_params p = {0};
  if (ok) {
    const char* type = flat_yaml_scalar(gains, "type");
    ok = type == NULL || strcmp(type, "indi") == 0;
    if (!ok) snprintf(error, (size_t)size, "controller.type %s: this example is indi", type);
  }
  /* Defaults as the built-in indi's (controller/linear/linear_indi.hpp). */
  ok = ok && read_real(gains, "K_x", 7.0, &p.K_x, error, size) &&
       read_real(gains, "G_hat", 1.0, &p.G_hat, error, size) &&
       read_real(gains, "G_hat_scale", 1.0, &p.G_hat_scale, error, size);
  if (ok && (!read_flag(gains, "actuator_unit_delay", &p.actuator_unit_delay) ||
             !read_flag(gains, "derivative_unit_delay", &p.derivative_unit_delay))) {
    snprintf(error, (size_t)size, "the unit delay flags are true or false");
    ok = false;
  }
  if (ok) {
    const char* type = flat_yaml_scalar(shape, "type");
    const char* signal = flat_yaml_scalar(shape, "signal");
    const char* relative = flat_yaml_scalar(shape, "relative_to_initial");
    ok = (type == NULL || strcmp(type, "step") == 0) &&
         (signal == NULL || strcmp(signal, facts->truth._buffer[f->x_index].name) == 0);
    if (!ok) snprintf(error, (size_t)size, "this example follows a step reference of the state");
    /* reference: the step of scenario/reference.hpp, `initial` before t_step_s, `value` from it. */
    ok = ok && read_real(shape, "initial", 0.0, &f->reference_initial, error, size) &&
         read_real(shape, "value", 1.0, &f->reference_value, error, size) &&
         read_real(shape, "t_step_s", 0.0, &f->t_step_s, error, size);
    f->reference_offset = relative != NULL && strcmp(relative, "true") == 0
                              ? facts->initial_truth._buffer[f->x_index]
                              : 0.0;
  }
  flat_yaml_free(gains);
  flat_yaml_free(shape);
  if (!ok) return false;
  f->period_ns = facts->period_ns;
  /* The period in s as indisim converts it (common/time.hpp): the same bits of T. */
  linear_indi_init(&f->law, &p, (double)facts->period_ns * 1e-9);
  snprintf(f->block_yaml, sizeof f->block_yaml,
           "# the seed 000 linear INDI law in C on Eclipse Cyclone DDS "
           "(examples/cyclone_controller)\ncontroller:\n  type: indi\n  K_x: %.17g\n  G_hat: "
           "%.17g\n  G_hat_scale: %.17g\n  actuator_unit_delay: %s\n  derivative_unit_delay: %s\n",
           p.K_x, p.G_hat, p.G_hat_scale, p.actuator_unit_delay ? "true" : "false",
           p.derivative_unit_delay ? "true" : "false");
  return true;
}

static double reference_at(const struct flight* f, int64_t step) {
  const double t_s = (double)(step * f->period_ns) * 1e-9;
  return f->reference_offset + (t_s >= f->t_step_s ? f->reference_value : f->reference_initial);
}

int main(int argc, char** argv) {
  const struct options o = parse_options(argc, argv);
  struct indisim_participant p;
  indisim_join_session(&p, o.domain, o.key.session);
  const dds_entity_t control =
      indisim_reader(&p, indisim_topic(&p, &RunControl_desc, "run_control"), INDISIM_CONTROL);
  const dds_entity_t measurements = indisim_reader(
      &p, indisim_topic(&p, &MeasurementFrames_desc, "measurement_frames"), INDISIM_STEP);
  const dds_entity_t commands = indisim_writer(
      &p, indisim_topic(&p, &ActuatorCommands_desc, "actuator_commands"), INDISIM_STEP);
  const dds_entity_t requests =
      indisim_writer(&p, indisim_topic(&p, &SwapRequest_desc, "swap_request"), INDISIM_CONTROL);
  const dds_entity_t decisions =
      indisim_reader(&p, indisim_topic(&p, &SwapDecision_desc, "swap_decision"), INDISIM_CONTROL);
  struct status status = {
      .writer = indisim_writer(&p, indisim_topic(&p, &ComponentStatus_desc, "component_status"),
                               INDISIM_STATUS)};
  snprintf(status.component_name, sizeof status.component_name, "controller:%s", o.name);
  status.sample = (ComponentStatus){.session = o.key.session,
                                    .run = o.key.run,
                                    .component_name = status.component_name,
                                    .step = -1,
                                    .reason = "",
                                    .block_yaml = ""};

  const dds_entity_t waitset = dds_create_waitset(p.participant);
  indisim_check(dds_waitset_attach(waitset, dds_create_readcondition(control, DDS_ANY_STATE), 0),
                "waitset");
  indisim_check(
      dds_waitset_attach(waitset, dds_create_readcondition(measurements, DDS_ANY_STATE), 1),
      "waitset");

  struct flight flight;
  bool configured = false, ready = false, requested = false, refused = false;
  int64_t next_step = -1; /* joined mid-run: starts at the first frame it receives */
  uint64_t request_id = 0;
  double command_values[1];
  ActuatorCommand entry = {.run = o.key.run,
                           .values = {._length = 1, ._maximum = 1, ._buffer = command_values}};
  ActuatorCommands sample = {.session = o.key.session,
                             .controller = (char*)o.name,
                             .entries = {._length = 1, ._maximum = 1, ._buffer = &entry}};
  const double give_up_s = indisim_now_s() + o.timeout_s;

  for (;;) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(50));
    void* buffers[kMaxSamples] = {NULL};
    dds_sample_info_t infos[kMaxSamples];

    /* Run control: the run's configuration (durable: it reaches a late joiner), its end. */
    dds_return_t n = dds_take(control, buffers, infos, kMaxSamples, kMaxSamples);
    indisim_check(n, "take run_control");
    for (dds_return_t i = 0; i < n; ++i) {
      const RunControl* c = buffers[i];
      if (!infos[i].valid_data || c->session != o.key.session) continue;
      if (c->command == RUN_SHUTDOWN) return refused;
      if (c->run != o.key.run) continue;
      if (c->command == RUN_END) {
        if (!configured) {
          fprintf(stderr, "cyclone_controller: run %08x-%u is over\n", (unsigned)o.key.session,
                  (unsigned)o.key.run);
          return 2;
        }
        publish(&status, COMPONENT_DONE, "");
        printf("run ended after step %" PRId64 "\n", status.sample.step);
        dds_sleepfor(DDS_MSECS(200)); /* the DONE sample is acknowledged before the exit */
        dds_delete(p.participant);
        return refused;
      }
      if (c->command == RUN_CONFIGURE && !configured) {
        char error[256] = "";
        if (!configure(&c->facts, &flight, error, sizeof error)) {
          char reason[300];
          snprintf(reason, sizeof reason, "controller %s: %s", o.name, error);
          publish(&status, COMPONENT_FAILED, reason);
          fprintf(stderr, "cyclone_controller: %s\n", reason);
          dds_sleepfor(DDS_MSECS(200));
          return 2;
        }
        configured = true;
        status.sample.block_yaml = flight.block_yaml;
        publish(&status, COMPONENT_CONFIGURING, "");
      }
    }
    if (n > 0) dds_return_loan(control, buffers, n);
    if (!configured && indisim_now_s() > give_up_s) {
      fprintf(stderr, "cyclone_controller: no run %08x-%u answered within %g s\n",
              (unsigned)o.key.session, (unsigned)o.key.run, o.timeout_s);
      return 2;
    }

    /* READY once both ends of every path matched: the plant's and the orchestrator's command
     * readers, the sensors' measurement writer (and the orchestrator's swap endpoints). */
    if (configured && !ready && indisim_matched_readers(commands) >= 2 &&
        indisim_matched_writers(measurements) >= 1 &&
        (!o.take_over ||
         (indisim_matched_readers(requests) >= 1 && indisim_matched_writers(decisions) >= 1))) {
      ready = true;
      publish(&status, COMPONENT_READY, "");
    }

    /* Measurements: one command per frame of this run, for the step it names. */
    n = dds_take(measurements, buffers, infos, kMaxSamples, kMaxSamples);
    indisim_check(n, "take measurement_frames");
    for (dds_return_t i = 0; i < n && configured; ++i) {
      const MeasurementFrames* frames = buffers[i];
      if (!infos[i].valid_data) continue;
      for (uint32_t e = 0; e < frames->entries._length; ++e) {
        const MeasurementFrame* frame = &frames->entries._buffer[e];
        if (frame->run != o.key.run) continue;
        ++status.sample.frames_in;
        if (next_step < 0) next_step = frame->step;
        if (frame->step != next_step) {
          ++status.sample.frames_out_of_order;
          continue;
        }
        command_values[0] = linear_indi_step(&flight.law, frame->values._buffer[flight.x_index],
                                             frame->values._buffer[flight.u_index],
                                             reference_at(&flight, frame->step));
        entry.step = frame->step;
        entry.t_sample_ns = frame->step * flight.period_ns;
        indisim_check(dds_write(commands, &sample), "write actuator_commands");
        status.sample.step = frame->step;
        status.sample.t_sample_ns = entry.t_sample_ns;
        ++next_step;
      }
    }
    if (n > 0) dds_return_loan(measurements, buffers, n);

    /* The take-over, once the orchestrator has heard this controller step (it counts the
     * shadowing from the first step a status reports). */
    if (ready && o.take_over && !requested && status.sample.frames_in > 0) {
      publish(&status, COMPONENT_READY, "");
      /* Identifies the request only: the answer echoes it. */
      request_id = ((uint64_t)getpid() << 32) ^ (uint64_t)(indisim_now_s() * 1e9);
      SwapRequest request = {.session = o.key.session,
                             .run = o.key.run,
                             .request_id = request_id,
                             .controller = (char*)o.name,
                             .step = -1,
                             .t_sample_ns = (int64_t)(o.take_over_at_s * 1e9 + 0.5)};
      indisim_check(dds_write(requests, &request), "write swap_request");
      requested = true;
    }
    n = dds_take(decisions, buffers, infos, kMaxSamples, kMaxSamples);
    indisim_check(n, "take swap_decision");
    for (dds_return_t i = 0; i < n; ++i) {
      const SwapDecision* d = buffers[i];
      if (!infos[i].valid_data || !requested || d->request_id != request_id) continue;
      if (d->accepted) {
        printf("swap to %s accepted: step %" PRId64 " (t = %.6g s)\n", o.name, d->step,
               (double)d->t_sample_ns * 1e-9);
      } else {
        fprintf(stderr, "cyclone_controller: swap to %s refused: %s\n", o.name, d->reason);
        refused = true;
      }
      fflush(stdout);
    }
    if (n > 0) dds_return_loan(decisions, buffers, n);

    if (configured && indisim_now_s() - status.last_published_s >= kHeartbeatPeriodS) {
      publish(&status, ready ? COMPONENT_READY : COMPONENT_CONFIGURING, "");
    }
  }
}
