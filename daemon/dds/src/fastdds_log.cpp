// Fast DDS's log routed to graspd's sinks; see fastdds_log.hpp.
#include "dds/fastdds_log.hpp"

#include <atomic>
#include <memory>
#include <mutex>

#include <fastdds/dds/log/Log.hpp>

namespace graspd::dds {

namespace flog = eprosima::fastdds::dds;

namespace {

std::atomic<int> quiet_spells{0};

class SinkConsumer : public flog::LogConsumer {
 public:
  explicit SinkConsumer(FastDdsLog::Sink sink) : sink_(std::move(sink)) {}
  void Consume(const flog::Log::Entry& e) override {
    if (quiet_spells.load() > 0) return;
    const FastDdsLog::Kind kind = e.kind == flog::Log::Kind::Error     ? FastDdsLog::Kind::Error
                                  : e.kind == flog::Log::Kind::Warning ? FastDdsLog::Kind::Warning
                                                                       : FastDdsLog::Kind::Info;
    sink_(kind, e.context.category != nullptr ? e.context.category : "", e.message);
  }

 private:
  FastDdsLog::Sink sink_;
};

}  // namespace

void FastDdsLog::routeTo(Sink sink) {
  flog::Log::ClearConsumers();
  flog::Log::RegisterConsumer(std::make_unique<SinkConsumer>(std::move(sink)));
}

FastDdsLog::QuietSpell::QuietSpell() {
  flog::Log::Flush();  // what came before is not held back
  quiet_spells.fetch_add(1);
}

FastDdsLog::QuietSpell::~QuietSpell() {
  flog::Log::Flush();
  quiet_spells.fetch_sub(1);
}

}  // namespace graspd::dds
