#include "bag/bag_file.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

namespace gridgaze::bag {

namespace {

constexpr int kSchemaVersion = 4;
constexpr int kMetadataVersion = 8;

std::string sqliteMessage(sqlite3* db) {
  return db != nullptr ? sqlite3_errmsg(db) : "out of memory";
}

// rosbag2 writes an infinite duration as the largest sec and nsec rmw knows.
void appendDuration(std::ostringstream& out, const char* name, std::int64_t ns) {
  out << "  " << name << ":\n";
  if (ns < 0) {
    out << "    sec: 2147483647\n    nsec: 4294967295\n";
  } else {
    out << "    sec: " << ns / 1000000000 << "\n    nsec: " << ns % 1000000000 << "\n";
  }
}

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace

std::string qosProfileYaml(bool reliable, bool transientLocal, int depth, std::int64_t leaseNs) {
  // rmw enums: history 1 keep last; reliability 1 reliable, 2 best effort; durability 1
  // transient local, 2 volatile; liveliness 1 automatic.
  std::ostringstream out;
  out << "- history: 1\n  depth: " << depth << "\n  reliability: " << (reliable ? 1 : 2)
      << "\n  durability: " << (transientLocal ? 1 : 2) << "\n";
  appendDuration(out, "deadline", -1);
  appendDuration(out, "lifespan", -1);
  out << "  liveliness: 1\n";
  appendDuration(out, "liveliness_lease_duration", leaseNs);
  out << "  avoid_ros_namespace_conventions: false";
  return out.str();
}

// ---- BagWriter ---------------------------------------------------------------------------

BagWriter::BagWriter(const std::filesystem::path& directory, BagWriterOptions options)
    : directory_(directory), options_(options) {
  if (std::filesystem::exists(directory)) {
    throw BagError("bag " + directory.string() + " already exists");
  }
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec) {
    throw BagError("cannot create bag directory " + directory.string() + ": " + ec.message());
  }
  database_ = directory / (directory.filename().string() + "_0.db3");
  if (sqlite3_open_v2(database_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                      nullptr) != SQLITE_OK) {
    const std::string why = sqliteMessage(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw BagError("cannot create " + database_.string() + ": " + why);
  }
  // rosbag2's write-optimised preset (sqlite_pragmas.hpp): the journal in memory and no fsync;
  // a commit then costs microseconds, and a crash loses at most the open batch.
  exec("PRAGMA journal_mode=MEMORY;");
  exec("PRAGMA synchronous=OFF;");
  exec(
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL);"
      "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,"
      "metadata TEXT NOT NULL);"
      "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,"
      "serialization_format TEXT NOT NULL,offered_qos_profiles TEXT NOT NULL,"
      "type_description_hash TEXT NOT NULL);"
      "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,"
      "encoding TEXT NOT NULL,encoded_message_definition TEXT NOT NULL,"
      "type_description_hash TEXT NOT NULL);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,"
      "timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
      "CREATE INDEX timestamp_idx ON messages (timestamp ASC);");
  exec(("INSERT INTO schema (schema_version, ros_distro) VALUES (" +
        std::to_string(kSchemaVersion) + ", '');")
           .c_str());
  if (sqlite3_prepare_v2(db_, "INSERT INTO messages (timestamp, topic_id, data) VALUES (?, ?, ?);",
                         -1, &insert_, nullptr) != SQLITE_OK) {
    throw BagError("cannot prepare the insert into " + database_.string() + ": " +
                   sqliteMessage(db_));
  }
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (const std::exception&) {
    // Nothing to report to from a destructor; close() explicitly to see the error.
  }
}

void BagWriter::exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error != nullptr ? error : sqliteMessage(db_);
    sqlite3_free(error);
    throw BagError(database_.string() + ": " + why);
  }
}

std::int64_t BagWriter::addTopic(const BagTopic& topic) {
  if (db_ == nullptr) {
    throw BagError("bag " + directory_.string() + " is closed");
  }
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "INSERT INTO topics (name, type, serialization_format, "
                         "offered_qos_profiles, type_description_hash) VALUES (?, ?, ?, ?, ?);",
                         -1, &statement, nullptr) != SQLITE_OK) {
    throw BagError(database_.string() + ": " + sqliteMessage(db_));
  }
  const std::string* texts[] = {&topic.name, &topic.type, &topic.serializationFormat,
                                &topic.offeredQosProfiles, &topic.typeDescriptionHash};
  for (int i = 0; i < 5; ++i) {
    sqlite3_bind_text(statement, i + 1, texts[i]->c_str(), static_cast<int>(texts[i]->size()),
                      SQLITE_TRANSIENT);
  }
  const int rc = sqlite3_step(statement);
  sqlite3_finalize(statement);
  if (rc != SQLITE_DONE) {
    throw BagError(database_.string() + ": cannot add topic " + topic.name + ": " +
                   sqliteMessage(db_));
  }
  BagTopic added = topic;
  added.id = sqlite3_last_insert_rowid(db_);
  topics_.push_back(added);
  counts_[added.id] = 0;
  return added.id;
}

void BagWriter::write(std::int64_t topicId, std::int64_t timestamp,
                      std::span<const std::uint8_t> data) {
  if (db_ == nullptr) {
    throw BagError("bag " + directory_.string() + " is closed");
  }
  const auto count = counts_.find(topicId);
  if (count == counts_.end()) {
    throw BagError("bag " + directory_.string() + ": no topic of id " + std::to_string(topicId));
  }
  if (!inTransaction_) {
    exec("BEGIN TRANSACTION;");
    inTransaction_ = true;
  }
  sqlite3_bind_int64(insert_, 1, timestamp);
  sqlite3_bind_int64(insert_, 2, topicId);
  // A zero-length blob would bind as NULL and break NOT NULL: bind an empty one explicitly.
  if (data.empty()) {
    sqlite3_bind_zeroblob(insert_, 3, 0);
  } else {
    sqlite3_bind_blob(insert_, 3, data.data(), static_cast<int>(data.size()), SQLITE_STATIC);
  }
  const int rc = sqlite3_step(insert_);
  sqlite3_reset(insert_);
  sqlite3_clear_bindings(insert_);
  if (rc != SQLITE_DONE) {
    throw BagError(database_.string() + ": cannot write a message: " + sqliteMessage(db_));
  }
  if (messages_ == 0) {
    first_ = timestamp;
    last_ = timestamp;
  }
  first_ = std::min(first_, timestamp);
  last_ = std::max(last_, timestamp);
  ++count->second;
  ++messages_;
  bytes_ += data.size();
  if (++pending_ >= options_.batchMessages) {
    flush();
  }
}

void BagWriter::flush() {
  if (inTransaction_) {
    exec("COMMIT;");
    inTransaction_ = false;
  }
  pending_ = 0;
}

std::string BagWriter::metadataYaml() const {
  const std::int64_t duration = messages_ > 0 ? last_ - first_ : 0;
  std::ostringstream out;
  out << "rosbag2_bagfile_information:\n"
      << "  version: " << kMetadataVersion << "\n"
      << "  storage_identifier: sqlite3\n"
      << "  duration:\n    nanoseconds: " << duration << "\n"
      << "  starting_time:\n    nanoseconds_since_epoch: " << first_ << "\n"
      << "  message_count: " << messages_ << "\n"
      << "  topics_with_message_count:\n";
  for (const BagTopic& t : topics_) {
    out << "    - topic_metadata:\n"
        << "        name: " << t.name << "\n"
        << "        type: " << quoted(t.type) << "\n"
        << "        serialization_format: " << t.serializationFormat << "\n"
        << "        offered_qos_profiles: " << quoted(t.offeredQosProfiles) << "\n"
        << "        type_description_hash: " << quoted(t.typeDescriptionHash) << "\n"
        << "      message_count: " << counts_.at(t.id) << "\n";
  }
  const std::string file = database_.filename().string();
  out << "  compression_format: \"\"\n"
      << "  compression_mode: \"\"\n"
      << "  relative_file_paths:\n    - " << file << "\n"
      << "  files:\n    - path: " << file << "\n"
      << "      starting_time:\n        nanoseconds_since_epoch: " << first_ << "\n"
      << "      duration:\n        nanoseconds: " << duration << "\n"
      << "      message_count: " << messages_ << "\n"
      << "  custom_data: ~\n"
      << "  ros_distro: \"\"\n";
  return out.str();
}

void BagWriter::close() {
  if (db_ == nullptr) {
    return;
  }
  flush();
  const std::string yaml = metadataYaml();
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, "INSERT INTO metadata (metadata_version, metadata) VALUES (?, ?);",
                         -1, &statement, nullptr) == SQLITE_OK) {
    sqlite3_bind_int(statement, 1, kMetadataVersion);
    sqlite3_bind_text(statement, 2, yaml.c_str(), static_cast<int>(yaml.size()), SQLITE_STATIC);
    sqlite3_step(statement);
  }
  sqlite3_finalize(statement);
  sqlite3_finalize(insert_);
  insert_ = nullptr;
  const int rc = sqlite3_close(db_);
  db_ = nullptr;
  std::ofstream out(directory_ / "metadata.yaml");
  out << yaml;
  out.close();
  if (rc != SQLITE_OK || !out) {
    throw BagError("closing bag " + directory_.string() + " failed");
  }
}

// ---- BagReader ---------------------------------------------------------------------------

namespace {

// The .db3 a path names: the file itself, the one metadata.yaml lists, or the only *.db3.
std::filesystem::path databaseOf(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw BagError("bag " + path.string() + " does not exist");
  }
  if (!std::filesystem::is_directory(path)) {
    return path;
  }
  std::ifstream metadata(path / "metadata.yaml");
  std::string line;
  while (std::getline(metadata, line)) {
    const auto dash = line.find("- ");
    const auto ext = line.rfind(".db3");
    if (line.find("path:") == std::string::npos && dash != std::string::npos &&
        ext != std::string::npos && ext + 4 == line.size()) {
      const std::filesystem::path listed = path / line.substr(dash + 2);
      if (std::filesystem::exists(listed)) {
        return listed;
      }
    }
  }
  std::vector<std::filesystem::path> found;
  for (const auto& entry : std::filesystem::directory_iterator(path)) {
    if (entry.path().extension() == ".db3") {
      found.push_back(entry.path());
    }
  }
  if (found.size() != 1) {
    throw BagError("bag " + path.string() + ": " +
                   (found.empty() ? "no .db3 file in it"
                                  : "several .db3 files and no metadata.yaml naming them"));
  }
  return found.front();
}

std::set<std::string> columnsOf(sqlite3* db, const std::string& table) {
  std::set<std::string> columns;
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db, ("PRAGMA table_info(" + table + ");").c_str(), -1, &statement,
                         nullptr) != SQLITE_OK) {
    return columns;
  }
  while (sqlite3_step(statement) == SQLITE_ROW) {
    columns.insert(reinterpret_cast<const char*>(sqlite3_column_text(statement, 1)));
  }
  sqlite3_finalize(statement);
  return columns;
}

std::string textColumn(sqlite3_stmt* statement, int column) {
  const unsigned char* text = sqlite3_column_text(statement, column);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace

BagReader::BagReader(const std::filesystem::path& path) : database_(databaseOf(path)) {
  if (sqlite3_open_v2(database_.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    const std::string why = sqliteMessage(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw BagError("cannot open " + database_.string() + ": " + why);
  }
  // sqlite3 opens lazily: the first query finds out whether the file is a database at all.
  const std::string where = database_.string();
  for (const char* table : {"topics", "messages"}) {
    std::set<std::string> columns;
    char* error = nullptr;
    if (sqlite3_exec(db_, "SELECT count(*) FROM sqlite_master;", nullptr, nullptr, &error) !=
        SQLITE_OK) {
      const std::string why = error != nullptr ? error : sqliteMessage(db_);
      sqlite3_free(error);
      sqlite3_close(db_);
      db_ = nullptr;
      throw BagError(where + " is not a readable SQLite database: " + why);
    }
    columns = columnsOf(db_, table);
    const std::vector<std::string> needed =
        std::string(table) == "topics"
            ? std::vector<std::string>{"id", "name", "type", "serialization_format"}
            : std::vector<std::string>{"id", "topic_id", "timestamp", "data"};
    for (const std::string& column : needed) {
      if (columns.count(column) == 0) {
        sqlite3_close(db_);
        db_ = nullptr;
        throw BagError(where + " is no rosbag2 bag: " +
                       (columns.empty()
                            ? "table " + std::string(table) + " is missing"
                            : "table " + std::string(table) + " has no column " + column));
      }
    }
  }
  if (!columnsOf(db_, "schema").empty()) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db_, "SELECT max(schema_version) FROM schema;", -1, &statement,
                           nullptr) == SQLITE_OK &&
        sqlite3_step(statement) == SQLITE_ROW) {
      schemaVersion_ = sqlite3_column_int(statement, 0);
    }
    sqlite3_finalize(statement);
  }
  const std::set<std::string> topicColumns = columnsOf(db_, "topics");
  const bool qos = topicColumns.count("offered_qos_profiles") > 0;
  const bool hash = topicColumns.count("type_description_hash") > 0;
  const std::string sql = std::string("SELECT id, name, type, serialization_format") +
                          (qos ? ", offered_qos_profiles" : ", ''") +
                          (hash ? ", type_description_hash" : ", ''") + " FROM topics ORDER BY id;";
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
    const std::string why = sqliteMessage(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw BagError(where + ": cannot read the topics: " + why);
  }
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(statement)) == SQLITE_ROW) {
    topics_.push_back({sqlite3_column_int64(statement, 0), textColumn(statement, 1),
                       textColumn(statement, 2), textColumn(statement, 3), textColumn(statement, 4),
                       textColumn(statement, 5)});
  }
  sqlite3_finalize(statement);
  if (rc != SQLITE_DONE) {
    const std::string why = sqliteMessage(db_);
    sqlite3_close(db_);
    db_ = nullptr;
    throw BagError(where + ": the topics table cannot be read to its end: " + why);
  }
}

BagReader::~BagReader() {
  sqlite3_close(db_);
}

const BagTopic* BagReader::topic(std::int64_t id) const {
  for (const BagTopic& t : topics_) {
    if (t.id == id) {
      return &t;
    }
  }
  return nullptr;
}

std::uint64_t BagReader::messageCount() {
  sqlite3_stmt* statement = nullptr;
  std::uint64_t count = 0;
  if (sqlite3_prepare_v2(db_, "SELECT count(*) FROM messages;", -1, &statement, nullptr) ==
          SQLITE_OK &&
      sqlite3_step(statement) == SQLITE_ROW) {
    count = static_cast<std::uint64_t>(sqlite3_column_int64(statement, 0));
  }
  sqlite3_finalize(statement);
  return count;
}

void BagReader::forEach(const std::function<bool(const BagMessage&)>& visit) {
  sqlite3_stmt* statement = nullptr;
  if (sqlite3_prepare_v2(db_,
                         "SELECT id, topic_id, timestamp, data FROM messages ORDER BY timestamp "
                         "ASC, id ASC;",
                         -1, &statement, nullptr) != SQLITE_OK) {
    throw BagError(database_.string() + ": cannot read the messages: " + sqliteMessage(db_));
  }
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(statement)) == SQLITE_ROW) {
    BagMessage m;
    m.id = sqlite3_column_int64(statement, 0);
    m.topicId = sqlite3_column_int64(statement, 1);
    m.timestamp = sqlite3_column_int64(statement, 2);
    const int type = sqlite3_column_type(statement, 3);
    if (topic(m.topicId) == nullptr || (type != SQLITE_BLOB && type != SQLITE_TEXT)) {
      ++skipped_;
      continue;
    }
    const auto* bytes = static_cast<const std::uint8_t*>(sqlite3_column_blob(statement, 3));
    m.data = {bytes, static_cast<std::size_t>(sqlite3_column_bytes(statement, 3))};
    if (!visit(m)) {
      rc = SQLITE_DONE;
      break;
    }
  }
  const std::string why = sqliteMessage(db_);
  sqlite3_finalize(statement);
  if (rc != SQLITE_DONE) {
    throw BagError(database_.string() + ": the messages cannot be read to their end (" + why +
                   "): a truncated or corrupt file");
  }
}

}  // namespace gridgaze::bag
