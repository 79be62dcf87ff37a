<?xml version="1.0" encoding="UTF-8" ?>
<!-- indisim QoS: one profile per traffic class, loaded explicitly (never from the working directory).
     participant: lease 3.5 s, the default timeouts.heartbeat_s (2.5 s) + 1 s, announcements every 0.5 s;
              indisim run and batch replace the lease by their scenarios' heartbeat timeout + 1 s
              (INDISIM_DDS_LEASE_S, common/dds/participant.hpp says why), so that a silent peer is
              reported by the heartbeat watchdog before discovery drops its matches.
     step:    lockstep data (truth, measurement, command frames, grants): RELIABLE, VOLATILE, KEEP_ALL,
              heartbeat 50 ms so one lost packet costs 50 ms, not 3 s; synchronous publication. The
              frames of a session travel in one instance (each sample holds the runs that advanced
              together), so no per-instance depth can bound them: KEEP_ALL keeps every sample until
              each reader acknowledged it (at most the lookahead of 32 steps per run is outstanding).
              nackSupressionDuration 50 ms: after each sample the writer arms a per-reader timer that
              ends the sample's UNDERWAY state (NACKs for it are ignored until then); with the default
              0 the timer fires at once, so every sample woke the event thread once per reader (7 500
              wake-ups a second per node, a tenth of a core each on these VMs). Armed for 50 ms it
              covers every sample written meanwhile. A lost sample is then repaired after at most
              about 100 ms instead of 50 (the suppression plus the next heartbeat); shared memory
              loses none.
     step_local: the same traffic when every component is in one process (indisim run --mode inprocess):
              Fast DDS then delivers each sample synchronously inside write(), so nothing can be lost,
              and BEST_EFFORT skips the reliable writer/reader proxies, whose bookkeeping costs about ten
              system calls per sample on these machines. Never used between processes.
     observe: a reader that only watches the step traffic (indisim echo): BEST_EFFORT, so the writers
              neither wait for its acknowledgements nor repair what it misses; it never slows a run.
     control: run control and summaries: RELIABLE, TRANSIENT_LOCAL (late joiners get the run), KEEP_LAST 8.
     Writer memory (historyMemoryPolicy): by default Fast DDS allocates every sample a writer keeps at the
              largest size its type can describe (unbounded sequences and strings counted at 100 elements
              and 255 bytes: about 267 kB for RunControl, 54 kB for StepGrant, for samples of 0.1 to a few kB)
              and keeps that memory for reuse, so a writer holds the most samples it ever kept at once, at
              that size each. A lane's run control writer keeps the samples of ended runs until it can
              unregister their instances, and its grant writer every grant not yet acknowledged, which
              under load add up to hundreds of samples (preallocated: 330 MB in the batch process after 3000
              runs at load 20). So the control writers allocate each sample at its own size and free it when it
              leaves the history (DYNAMIC, a few samples a run), and the step writers, which write every
              step, allocate at the size needed and reuse (DYNAMIC_REUSABLE: nothing allocated per step
              once the largest number in flight was reached). The readers keep the default: with DYNAMIC
              readers, Fast DDS 2.9.1 lost run control samples (components of a batch lane never became
              ready).
     status:  component status/heartbeat: RELIABLE, TRANSIENT_LOCAL, KEEP_LAST 1 (only the newest matters);
              the reader keeps 2: a component unregisters a run's status instance right after its final
              status (in one process at once), and the unregistration, a change of the instance like any
              sample, would otherwise replace the final status before the reader took it.
     Control, status and grants are keyed by (session, run), the frames by session: resource limits are
     unlimited (0), because Fast DDS's default of 10 instances would refuse the eleventh run a set of
     processes serves; once a run ended, the components unregister its status instances and the
     orchestrator its run control, grant, summary and swap decision instances, as soon as the writer has
     nothing unacknowledged (dds::Writer::forget says why not earlier), so memory stays bounded. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="indisim_participant">
      <rtps>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec><nanosec>500000000</nanosec></leaseDuration>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <data_writer profile_name="step">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <nackSupressionDuration><sec>0</sec><nanosec>50000000</nanosec></nackSupressionDuration>
        <heartbeatPeriod><sec>0</sec><nanosec>50000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC_REUSABLE</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="step">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="step_local">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
    </data_writer>
    <data_reader profile_name="step_local">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <data_reader profile_name="observe">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="control">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>DYNAMIC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="control">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>

    <data_writer profile_name="status">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>SYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="status">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples><max_instances>0</max_instances>
          <max_samples_per_instance>0</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
    </data_reader>
  </profiles>
</dds>
