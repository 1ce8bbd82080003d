// BagWriter and BagReader: a rosbag2-compatible SQLite3 bag (issue 21), a directory holding
// metadata.yaml and <name>_0.db3, written and read through the real sqlite3 library. Knows
// nothing of DDS: rows are topic records and opaque serialized messages.
//
// The schema is rosbag2's sqlite3 storage plugin at schema version 4 (ros2/rosbag2,
// rosbag2_storage_sqlite3/src/rosbag2_storage_sqlite3/sqlite_storage.cpp, initialize(), commit
// 02860327af01, as in Jazzy and later): tables schema(schema_version, ros_distro),
// metadata(id, metadata_version, metadata), topics(id, name, type, serialization_format,
// offered_qos_profiles, type_description_hash), message_definitions(...), messages(id, topic_id,
// timestamp, data) and the index timestamp_idx. metadata.yaml follows BagMetadata version 8
// (rosbag2_storage/bag_metadata.hpp). Reading also accepts bags of schema 2 and 3 (no
// type_description_hash column), as rosbag2 does.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace gridgaze::bag {

// A bag that cannot be opened, read or written; the message names the file and what is wrong.
class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BagTopic {
  std::int64_t id = 0;  // the topics table's row id (assigned by the writer)
  std::string name;     // e.g. "/team1/robot2/gridgaze/percepts"
  std::string type;     // e.g. "gridgaze::Percepts" (the DDS type name)
  std::string serializationFormat = "cdr";
  std::string offeredQosProfiles;  // rosbag2's YAML list (qosProfileYaml)
  std::string typeDescriptionHash;
};

// One messages row. `data` points into the reader's statement: valid during the callback only.
struct BagMessage {
  std::int64_t id = 0;
  std::int64_t topicId = 0;
  std::int64_t timestamp = 0;  // ns since the epoch
  std::span<const std::uint8_t> data;
};

// rosbag2's offered_qos_profiles text (metadata version 8: rmw enum numbers) for one writer:
// history keep-last `depth`, reliable or best effort, transient-local or volatile, automatic
// liveliness with `leaseNs` (< 0: infinite), deadline and lifespan infinite.
std::string qosProfileYaml(bool reliable, bool transientLocal, int depth, std::int64_t leaseNs);

struct BagWriterOptions {
  // Rows per transaction: a commit costs a journal write, one per row would cap the rate.
  std::size_t batchMessages = 500;
};

class BagWriter {
 public:
  // Creates `directory` (it must not exist, as with ros2 bag record) with <leaf>_0.db3 inside.
  explicit BagWriter(const std::filesystem::path& directory, BagWriterOptions options = {});
  ~BagWriter();  // close(), errors swallowed (call close() to see them)
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  // Adds a topics row; returns its id (BagTopic::id is ignored).
  std::int64_t addTopic(const BagTopic& topic);
  void write(std::int64_t topicId, std::int64_t timestamp, std::span<const std::uint8_t> data);
  // Commits the open transaction: what was written so far is on disk.
  void flush();
  // Commits, writes metadata.yaml and the metadata row, closes the database. Idempotent.
  void close();

  std::uint64_t messages() const { return messages_; }
  std::uint64_t bytes() const { return bytes_; }  // sum of the data blobs
  const std::map<std::int64_t, std::uint64_t>& countsByTopic() const { return counts_; }
  const std::filesystem::path& directory() const { return directory_; }
  const std::filesystem::path& databasePath() const { return database_; }

 private:
  void exec(const char* sql);
  std::string metadataYaml() const;

  std::filesystem::path directory_;
  std::filesystem::path database_;
  BagWriterOptions options_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  bool inTransaction_ = false;
  std::size_t pending_ = 0;
  std::vector<BagTopic> topics_;
  std::map<std::int64_t, std::uint64_t> counts_;
  std::uint64_t messages_ = 0;
  std::uint64_t bytes_ = 0;
  std::int64_t first_ = 0;
  std::int64_t last_ = 0;
};

class BagReader {
 public:
  // `path`: a bag directory (its metadata.yaml names the .db3; without one, the single *.db3 in
  // it) or a .db3 file. Refuses with BagError a missing file, a file that is no SQLite database,
  // and a database without rosbag2's topics and messages tables and columns.
  explicit BagReader(const std::filesystem::path& path);
  ~BagReader();
  BagReader(const BagReader&) = delete;
  BagReader& operator=(const BagReader&) = delete;

  const std::vector<BagTopic>& topics() const { return topics_; }
  const BagTopic* topic(std::int64_t id) const;
  int schemaVersion() const { return schemaVersion_; }  // 0 when the schema table is absent
  const std::filesystem::path& databasePath() const { return database_; }

  // Calls `visit` for every message in rosbag2's read order (timestamp, then id) until it
  // returns false. Rows whose topic_id names no topic or whose data is no blob are counted in
  // skipped() and not visited. Throws BagError when the database breaks off (truncated file).
  void forEach(const std::function<bool(const BagMessage&)>& visit);
  std::uint64_t skipped() const { return skipped_; }
  std::uint64_t messageCount();  // SELECT count(*)

 private:
  std::filesystem::path database_;
  sqlite3* db_ = nullptr;
  std::vector<BagTopic> topics_;
  int schemaVersion_ = 0;
  std::uint64_t skipped_ = 0;
};

}  // namespace gridgaze::bag
