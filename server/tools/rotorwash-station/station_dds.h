// The station's DDS side: one participant from the XML profile, a writer for
// every input topic and a reader for every output topic of the ICD, with the
// QoS of the ICD table (rw/server/icd_topics.h, station role). Readers hand
// every sample (and every dispose / unregister) to the Recorder and, if one is
// given, to the LiveModel of the views, which also sees the aircraft and
// persons this station writes.
// With a security file the participant uses DDS Security, and only the
// writers its permissions allow exist. A topic given a filter is read
// through a ContentFilteredTopic with Fast DDS's default SQL filter
// (DDS 1.4 Annex B: `object_id LIKE 's03_%' OR object_id = 'go'`),
// evaluated by this station's reader: the daemon's writers evaluate no
// filter (rw/server/icd_topics.h), so refused samples still arrive and are
// dropped here.
//
// Thread safety: Write*, Dispose and Matched are called from the player
// thread (and feed the LiveModel from it); the readers' listeners run on Fast
// DDS threads and only call the Recorder and the LiveModel.
#ifndef RW_STATION_STATION_DDS_H_
#define RW_STATION_STATION_DDS_H_

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "live_model.h"
#include "recorder.h"
#include "rw/core/status.h"
#include "script.h"

namespace rw::station {

class StationDds {
 public:
  struct Options {
    std::string profile_path;  // Fast DDS XML profile file.
    uint32_t domain_id = 0;    // DDS domain id (0..232).
    bool record_inputs = false;  // Also read the input topics (other stations' writes).
    std::map<InputTopic, QosOverride> writer_qos;  // Deliberate departures from the ICD QoS.
    LiveModel* live = nullptr;  // If set: fed every sample received and every aircraft /
                                // person written or disposed; must outlive the object.
    bool create_writers = true;  // false: no writers at all (watch: publishes nothing).
    // DDS Security file (rw::server::LoadDdsSecurityFile); "" = no security.
    std::string security_file;
    // The input topics the script writes. With DDS Security, a writer that
    // access control refuses is an error for these topics and is left out
    // (with a note) for the others, so a read-only identity can still record.
    std::vector<InputTopic> used_topics;
    // Content filters: topic short name ("object_pose") -> SQL filter
    // expression over the fields of its type (--filter).
    std::map<std::string, std::string> filters;
  };

  // Creates the participant and every entity. recorder must outlive the
  // returned object. Fails naming the profile, domain or topic; a filter
  // expression Fast DDS refuses fails naming the topic and the expression,
  // and sets *bad_filter (if given) to true.
  static core::Result<std::unique_ptr<StationDds>> Create(const Options& options,
                                                          Recorder* recorder,
                                                          bool* bad_filter = nullptr);
  // Deletes every entity (the writers unregister and dispose their instances).
  ~StationDds();
  StationDds(const StationDds&) = delete;
  StationDds& operator=(const StationDds&) = delete;

  // Writes one sample of its topic. Fails if Fast DDS refuses it.
  core::Status Write(const RawSample& sample);
  // Disposes instance key of topic.
  core::Status Dispose(InputTopic topic, const std::string& key);
  // Waits up to timeout_s (s) until the reliable writers' samples (and
  // disposes) are acknowledged by their readers.
  void WaitForAcks(double timeout_s);
  // Returns the number of readers matched by the writer of topic.
  int Matched(InputTopic topic) const;
  // Leaks the participant on purpose, so that its destructor does not clean up
  // (a crashing station's instances are not disposed).
  void Abandon() { abandoned_ = true; }

 private:
  StationDds() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool abandoned_ = false;
};

}  // namespace rw::station

#endif  // RW_STATION_STATION_DDS_H_
