// FastDdsLog: where Fast DDS's own log goes — its errors and warnings (a security plugin's
// refusal of a certificate or of a topic, a transport that cannot open) — instead of its
// default coloured stdout: graspd's logger, graspctl's stderr. And a quiet spell for an attempt
// whose refusal is expected and said otherwise (graspctl watch trying the result reader that an
// observer's permissions refuse). Lifecycle only: never on a real-time path (Fast DDS's logging
// thread calls the sink).
#pragma once

#include <functional>
#include <string>

namespace graspd::dds {

class FastDdsLog {
 public:
  enum class Kind { Error, Warning, Info };
  // (kind, Fast DDS's category such as "SECURITY", message). Called on Fast DDS's log thread.
  using Sink = std::function<void(Kind kind, const std::string& category, const std::string& message)>;

  // Replaces every consumer of Fast DDS's log with the sink (once per process; a later call
  // replaces the sink).
  static void routeTo(Sink sink);

  // While one lives, Fast DDS's entries are dropped; its end waits for the entries queued so far.
  class QuietSpell {
   public:
    QuietSpell();
    ~QuietSpell();
    QuietSpell(const QuietSpell&) = delete;
    QuietSpell& operator=(const QuietSpell&) = delete;
  };
};

}  // namespace graspd::dds
