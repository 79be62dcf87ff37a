// In-process delivery of the step topics (`--mode inprocess`): a writer whose matched readers are
// all in this process hands each sample to them by a direct call, so a control step costs no
// serialisation, no Fast DDS history and no deserialisation. It is a transport below the nodes:
// Writer::write and Reader (participant.hpp) choose it, the nodes cannot tell, and every reader
// still gets the samples through its dispatcher, in the order they were written.
//
// The Fast DDS entities stay as they are: they match, count their peers for readiness (READY waits
// for both ends of every path), and carry the samples of every writer in another process (a
// hot-plugged controller, a foreign writer). Only a writer whose matched readers are exactly the
// readers of its channel in this process delivers locally; once it has a reader elsewhere it
// writes through Fast DDS for good, and the readers here get those samples from Fast DDS after the
// ones delivered before, so the order stays that of the writes.
//
// Only participants whose every peer is in this process use it (ParticipantOptions::local_only),
// whose readers dispatch on a dedicated thread (Dispatcher::Mode::dedicated_thread): delivery
// posts to the reader and never runs its work in the writer's call.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include <fastdds/rtps/common/GuidPrefix_t.hpp>

namespace indisim::dds {

/// A reader's end of a channel: takes a copy of one sample (of the channel's type) written here.
class LocalInbox {
 public:
  virtual ~LocalInbox() = default;
  /// `writer`: the participant that wrote it (what Fast DDS's SampleInfo would name).
  virtual void deliver(const void* sample,
                       const eprosima::fastrtps::rtps::GuidPrefix_t& writer) = 0;
};

/// The readers of one topic in one partition within this process.
class LocalChannel {
 public:
  void attach(LocalInbox* inbox);
  void detach(LocalInbox* inbox);
  /// Hands `sample` to every inbox attached, when they are the writer's `matched_readers` (every
  /// reader it matched is here); false, delivering nothing, when they are not.
  bool deliver(const void* sample, const eprosima::fastrtps::rtps::GuidPrefix_t& writer,
               int matched_readers);

 private:
  std::mutex mutex_;
  std::vector<LocalInbox*> inboxes_;
};

/// The channel of `topic` in `partition` in this process (made on first use and kept: a process
/// has a handful, one per step topic and session).
LocalChannel& local_channel(const std::string& partition, const std::string& topic);

}  // namespace indisim::dds
