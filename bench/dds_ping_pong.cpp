// The raw Fast DDS hop the lockstep target (scripts/bench) is measured against: two processes, one
// TruthFrame of the demo's size bounced back and forth, RELIABLE, KEEP_LAST 1, synchronous
// publication, default transports, the echo written from the reader listener (the cheapest delivery
// path). Prints the median round trip and the raw hop (half of it) in microseconds.
//
//   indisim_dds_ping_pong [round_trips] [points] [signals] [domain]
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>
#include <vector>

#include "idl/TruthFrame.h"
#include "idl/TruthFramePubSubTypes.h"

using namespace eprosima::fastdds::dds;

namespace {

struct Endpoint : public DataReaderListener {
  DomainParticipant* participant = nullptr;
  DataWriter* writer = nullptr;
  DataReader* reader = nullptr;
  bool echo = false;
  std::mutex mutex;
  std::condition_variable arrived;
  long received = 0;
  TruthFrame sample;

  void on_data_available(DataReader* r) override {
    SampleInfo info;
    while (r->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (echo) {
        writer->write(&sample);
      } else {
        std::lock_guard lock(mutex);
        ++received;
        arrived.notify_one();
      }
    }
  }
};

void open(Endpoint& e, int domain, const char* out_topic, const char* in_topic) {
  auto* factory = DomainParticipantFactory::get_instance();
  e.participant = factory->create_participant(domain, PARTICIPANT_QOS_DEFAULT);
  TypeSupport type(new TruthFramePubSubType());
  type.register_type(e.participant);
  Topic* out = e.participant->create_topic(out_topic, type.get_type_name(), TOPIC_QOS_DEFAULT);
  Topic* in = e.participant->create_topic(in_topic, type.get_type_name(), TOPIC_QOS_DEFAULT);
  DataWriterQos wq = DATAWRITER_QOS_DEFAULT;
  wq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  wq.history().kind = KEEP_LAST_HISTORY_QOS;
  wq.history().depth = 1;
  wq.publish_mode().kind = SYNCHRONOUS_PUBLISH_MODE;
  DataReaderQos rq = DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = RELIABLE_RELIABILITY_QOS;
  rq.history().kind = KEEP_LAST_HISTORY_QOS;
  rq.history().depth = 1;
  e.writer = e.participant->create_publisher(PUBLISHER_QOS_DEFAULT)->create_datawriter(out, wq);
  e.reader =
      e.participant->create_subscriber(SUBSCRIBER_QOS_DEFAULT)->create_datareader(in, rq, &e);
  if (!e.writer || !e.reader) {
    std::fprintf(stderr, "cannot create entities\n");
    std::exit(1);
  }
}

void wait_matched(Endpoint& e) {
  PublicationMatchedStatus ps;
  SubscriptionMatchedStatus ss;
  for (int i = 0; i < 1000; ++i) {
    e.writer->get_publication_matched_status(ps);
    e.reader->get_subscription_matched_status(ss);
    if (ps.current_count > 0 && ss.current_count > 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  std::fprintf(stderr, "no match\n");
  std::exit(1);
}

}  // namespace

int main(int argc, char** argv) {
  const int round_trips = argc > 1 ? std::atoi(argv[1]) : 4000;
  const int points = argc > 2 ? std::atoi(argv[2]) : 11;
  const int signals = argc > 3 ? std::atoi(argv[3]) : 2;
  const int domain = argc > 4 ? std::atoi(argv[4]) : 77;
  setenv("SKIP_DEFAULT_XML", "1", 1);
  const pid_t child = fork();
  if (child == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    Endpoint echo;
    echo.echo = true;
    open(echo, domain, "pong", "ping");
    wait_matched(echo);
    pause();
    return 0;
  }
  Endpoint e;
  open(e, domain, "ping", "pong");
  wait_matched(e);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the echo side finish matching
  TruthFrame frame;
  frame.times_ns(std::vector<int64_t>(static_cast<std::size_t>(points), 0));
  frame.values(std::vector<double>(static_cast<std::size_t>(points * signals), 1.0));
  frame.applied_command(std::vector<double>(1, 0.0));
  std::vector<double> samples;
  samples.reserve(static_cast<std::size_t>(round_trips));
  for (int i = 0; i < round_trips + 200; ++i) {
    frame.step(i);
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock lock(e.mutex);
    const long before = e.received;
    lock.unlock();
    e.writer->write(&frame);
    lock.lock();
    if (!e.arrived.wait_for(lock, std::chrono::seconds(2), [&] { return e.received > before; })) {
      std::fprintf(stderr, "round trip %d lost\n", i);
      continue;
    }
    const auto stop = std::chrono::steady_clock::now();
    if (i >= 200)
      samples.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
  }
  std::sort(samples.begin(), samples.end());
  const double median = samples[samples.size() / 2];
  std::printf("dds ping-pong: %zu round trips, message %d points x %d signals\n", samples.size(),
              points, signals);
  std::printf("median round trip %.1f us; raw hop %.1f us; p90 round trip %.1f us\n", median,
              median / 2, samples[samples.size() * 9 / 10]);
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  e.participant->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(e.participant);
  return 0;
}
