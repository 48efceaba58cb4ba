// graspctl object-pose; see object_pose_command.hpp.
#include "object_pose_command.hpp"

#include <chrono>
#include <cmath>
#include <ostream>
#include <thread>

#include <Eigen/Geometry>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "config/document_file.hpp"
#include "dds/goal_message.hpp"
#include "dds/object_pose_inbox.hpp"
#include "planner_online/degrees.hpp"

namespace graspd::graspctl {

namespace {

// The goal file's object as a sample, moved as the options say; throws naming the field.
graspd::ObjectPoseSample sampleFromFile(const std::string& path, const ObjectPoseOptions& options) {
  const graspd::ObjectSpec spec = dds::graspGoal(config::readDocumentFile(path), "object-pose").goal.object_spec();
  graspd::ObjectPoseSample s;
  s.source(options.source);
  s.shape(spec.shape());
  s.dimensions(spec.dimensions());
  s.pose(spec.pose());
  s.latency(options.latency);
  if (options.position) {
    s.pose().position().x((*options.position)[0]);
    s.pose().position().y((*options.position)[1]);
    s.pose().position().z((*options.position)[2]);
  }
  const graspd::Quaternion& q = spec.pose().orientation();
  const Eigen::Quaterniond turned = Eigen::Quaterniond(Eigen::AngleAxisd(options.yaw_deg * online::kRadiansPerDegree, Eigen::Vector3d::UnitZ())) *
                                    Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z());
  s.pose().orientation().w(turned.w());
  s.pose().orientation().x(turned.x());
  s.pose().orientation().y(turned.y());
  s.pose().orientation().z(turned.z());
  (void)dds::observedObject(s);  // what graspd would refuse, refused here first
  return s;
}

}  // namespace

int runObjectPose(const std::string& path, const ClientOptions& client, const ObjectPoseOptions& options, std::ostream& out,
                  std::ostream& err) {
  graspd::ObjectPoseSample sample;
  try {
    sample = sampleFromFile(path, options);
  } catch (const std::exception& e) {
    err << "graspctl object-pose: " << e.what() << "\n";
    return 1;
  }
  installInterruptHandler();
  dds::DdsParticipant participant(transportOf(client), "graspctl-object-pose");
  eprosima::fastdds::dds::DataWriter& writer = participant.writer(dds::Topic::ObjectPose);
  const auto started = std::chrono::steady_clock::now();
  while (participant.matchedReaders(dds::Topic::ObjectPose) == 0) {
    if (interrupted.load()) return 130;
    if (secondsSince(started) > client.connect_timeout) {
      err << "graspctl object-pose: no graspd reads graspd/object_pose on DDS domain " << client.domain << " within "
          << client.connect_timeout << " s\n";
      return 4;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const graspd::Vector3& p = sample.pose().position();
  if (!client.json)
    out << "object-pose: \"" << sample.source() << "\" at (" << p.x() << ", " << p.y() << ", " << p.z() << ") m, "
        << options.rate << " Hz" << (options.duration > 0.0 ? ", for " + std::to_string(options.duration) + " s" : ", until Ctrl-C")
        << std::endl;  // at once: a test, or a user's script, waits for it
  const auto period = std::chrono::duration<double>(1.0 / options.rate);
  const auto first = std::chrono::steady_clock::now();
  long written = 0;
  for (auto next = first; !interrupted.load(); next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period)) {
    if (options.duration > 0.0 && secondsSince(first) >= options.duration) break;
    std::this_thread::sleep_until(next);
    if (writer.write(&sample)) ++written;
  }
  if (client.json)
    out << config::Json{{"object_pose", {{"source", sample.source()}, {"samples", written}}}}.dump() << "\n";  // a source may hold quotes
  else
    out << "object-pose: " << written << " samples written\n";
  return 0;
}

}  // namespace graspd::graspctl
