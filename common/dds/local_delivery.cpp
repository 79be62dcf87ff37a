#include "common/dds/local_delivery.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <utility>

namespace indisim::dds {

void LocalChannel::attach(LocalInbox* inbox) {
  std::lock_guard lock(mutex_);
  inboxes_.push_back(inbox);
}

void LocalChannel::detach(LocalInbox* inbox) {
  std::lock_guard lock(mutex_);
  inboxes_.erase(std::remove(inboxes_.begin(), inboxes_.end(), inbox), inboxes_.end());
}

bool LocalChannel::deliver(const void* sample, const eprosima::fastrtps::rtps::GuidPrefix_t& writer,
                           int matched_readers) {
  // Under the lock, so that no inbox is detached (its reader destroyed) while it takes the sample.
  std::lock_guard lock(mutex_);
  if (static_cast<int>(inboxes_.size()) != matched_readers) return false;
  for (LocalInbox* inbox : inboxes_) inbox->deliver(sample, writer);
  return true;
}

LocalChannel& local_channel(const std::string& partition, const std::string& topic) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, std::string>, std::unique_ptr<LocalChannel>> channels;
  std::lock_guard lock(mutex);
  auto& channel = channels[{partition, topic}];
  if (!channel) channel = std::make_unique<LocalChannel>();
  return *channel;
}

}  // namespace indisim::dds
