// BagWriter / BagReader (issue 21): the rows and schema of a bag written here, checked with the
// sqlite3 library itself, and bags that are truncated, foreign or corrupt refused with a message
// naming what is wrong.
#include "bag/bag_file.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace gridgaze::bag {
namespace {

namespace fs = std::filesystem;

class BagDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("gridgaze_bag_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

// Runs `sql` on `db`, returning the first column of every row, joined by '|'.
std::string query(const fs::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  std::string out;
  if (sqlite3_prepare_v2(handle, sql.c_str(), -1, &statement, nullptr) == SQLITE_OK) {
    while (sqlite3_step(statement) == SQLITE_ROW) {
      const unsigned char* text = sqlite3_column_text(statement, 0);
      const std::string row = text != nullptr ? reinterpret_cast<const char*>(text) : "";
      out.append(out.empty() ? 0 : 1, '|').append(row);
    }
  }
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  return out;
}

void exec(const fs::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "");
  sqlite3_close(handle);
}

BagTopic named(const std::string& name, const std::string& type) {
  BagTopic topic;
  topic.name = name;
  topic.type = type;
  return topic;
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(BagDir, WritesRosbag2SchemaRowsAndMetadata) {
  const fs::path dir = root_ / "run";
  {
    BagWriter writer(dir, {.batchMessages = 2});
    const auto a = writer.addTopic({0, "/team1/robot1/gridgaze/ball", "gridgaze::BallModel", "cdr",
                                    qosProfileYaml(false, false, 1, 1000000000), ""});
    const auto b = writer.addTopic(named("/team1/robot2/gridgaze/ball", "gridgaze::BallModel"));
    EXPECT_EQ(a, 1);
    EXPECT_EQ(b, 2);
    const std::vector<std::uint8_t> x{0, 1, 0, 0, 0xAA};
    const std::vector<std::uint8_t> y{0, 1, 0, 0};
    writer.write(a, 30, x);
    writer.write(b, 10, y);
    writer.write(a, 20, x);
    EXPECT_EQ(writer.messages(), 3U);
    EXPECT_EQ(writer.bytes(), 14U);  // 5 + 4 + 5
    EXPECT_EQ(writer.countsByTopic().at(a), 2U);
    writer.close();
  }
  const fs::path db = dir / "run_0.db3";
  ASSERT_TRUE(fs::exists(db));
  // rosbag2 schema version 4: the tables and the topics columns, in order.
  EXPECT_EQ(query(db, "SELECT schema_version FROM schema"), "4");
  EXPECT_EQ(query(db, "SELECT name FROM sqlite_master WHERE type='table' ORDER BY name"),
            "message_definitions|messages|metadata|schema|topics");
  EXPECT_EQ(query(db, "SELECT name FROM pragma_table_info('topics')"),
            "id|name|type|serialization_format|offered_qos_profiles|type_description_hash");
  EXPECT_EQ(query(db, "SELECT name FROM pragma_table_info('messages')"),
            "id|topic_id|timestamp|data");
  EXPECT_EQ(query(db, "SELECT timestamp FROM messages ORDER BY id"), "30|10|20");
  EXPECT_EQ(query(db, "SELECT hex(data) FROM messages WHERE id = 1"), "00010000AA");
  EXPECT_EQ(query(db, "SELECT serialization_format FROM topics ORDER BY id"), "cdr|cdr");
  // Best effort (2), volatile (2), keep last (1) depth 1, a 1 s lease.
  const std::string qos = query(db, "SELECT offered_qos_profiles FROM topics WHERE id = 1");
  EXPECT_NE(qos.find("reliability: 2"), std::string::npos) << qos;
  EXPECT_NE(qos.find("durability: 2"), std::string::npos) << qos;
  EXPECT_NE(qos.find("liveliness_lease_duration:\n    sec: 1\n    nsec: 0"), std::string::npos)
      << qos;
  const std::string yaml = readAll(dir / "metadata.yaml");
  EXPECT_NE(yaml.find("storage_identifier: sqlite3"), std::string::npos);
  EXPECT_NE(yaml.find("message_count: 3"), std::string::npos);
  // Duration: last - first timestamp = 30 - 10 ns; start 10.
  EXPECT_NE(yaml.find("duration:\n    nanoseconds: 20"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("nanoseconds_since_epoch: 10"), std::string::npos);
  EXPECT_NE(yaml.find("name: /team1/robot1/gridgaze/ball"), std::string::npos);
  EXPECT_NE(yaml.find("    - run_0.db3"), std::string::npos);
  EXPECT_EQ(query(db, "SELECT metadata_version FROM metadata"), "8");

  // Read back in rosbag2's order: timestamp, then id: 10 (b), 20 (a), 30 (a).
  BagReader reader(dir);
  EXPECT_EQ(reader.schemaVersion(), 4);
  ASSERT_EQ(reader.topics().size(), 2U);
  EXPECT_EQ(reader.topics()[1].name, "/team1/robot2/gridgaze/ball");
  std::vector<std::int64_t> times;
  std::vector<std::int64_t> topics;
  std::vector<std::size_t> sizes;
  reader.forEach([&](const BagMessage& m) {
    times.push_back(m.timestamp);
    topics.push_back(m.topicId);
    sizes.push_back(m.data.size());
    return true;
  });
  EXPECT_EQ(times, (std::vector<std::int64_t>{10, 20, 30}));
  EXPECT_EQ(topics, (std::vector<std::int64_t>{2, 1, 1}));
  EXPECT_EQ(sizes, (std::vector<std::size_t>{4, 5, 5}));
  EXPECT_EQ(reader.messageCount(), 3U);
  EXPECT_EQ(reader.skipped(), 0U);
  // The .db3 itself opens too.
  EXPECT_EQ(BagReader(db).topics().size(), 2U);
}

TEST_F(BagDir, RefusesToOverwriteABag) {
  fs::create_directories(root_ / "exists");
  EXPECT_THROW(BagWriter(root_ / "exists"), BagError);
}

// The message of the BagError opening `path` throws (empty when none).
std::string openError(const fs::path& path) {
  try {
    BagReader reader(path);
  } catch (const BagError& e) {
    return e.what();
  }
  return {};
}

TEST_F(BagDir, RefusesMissingForeignAndIncompleteFiles) {
  EXPECT_NE(openError(root_ / "nothing").find("does not exist"), std::string::npos);
  EXPECT_NE(openError(root_).find("no .db3 file"), std::string::npos);

  const fs::path text = root_ / "text.db3";
  std::ofstream(text) << "this is not a database, only some text that is long enough to fail\n";
  EXPECT_NE(openError(text).find("not a readable SQLite database"), std::string::npos)
      << openError(text);

  const fs::path noMessages = root_ / "no_messages.db3";
  exec(noMessages,
       "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT, "
       "serialization_format TEXT);");
  EXPECT_NE(openError(noMessages).find("table messages is missing"), std::string::npos)
      << openError(noMessages);

  const fs::path badColumns = root_ / "bad_columns.db3";
  exec(
      badColumns,
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT, type TEXT, "
      "serialization_format TEXT);"
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER, stamp INTEGER, data BLOB);");
  EXPECT_NE(openError(badColumns).find("table messages has no column timestamp"), std::string::npos)
      << openError(badColumns);
}

TEST_F(BagDir, ReadsAnOlderSchemaAndSkipsRowsOfNoTopic) {
  // A schema-2 bag (no type_description_hash, no schema table): rows of topic 7 name no topic
  // and one row's data is NULL; both are skipped and counted.
  const fs::path db = root_ / "old.db3";
  exec(db,
       "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
       "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
       "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
       "timestamp INTEGER NOT NULL, data BLOB);"
       "INSERT INTO topics VALUES (1, '/chatter', 'std_msgs/msg/String', 'cdr', '');"
       "INSERT INTO messages VALUES (1, 1, 5, x'00010000');"
       "INSERT INTO messages VALUES (2, 7, 6, x'00010000');"
       "INSERT INTO messages VALUES (3, 1, 7, NULL);");
  BagReader reader(db);
  EXPECT_EQ(reader.schemaVersion(), 0);
  ASSERT_EQ(reader.topics().size(), 1U);
  EXPECT_EQ(reader.topics()[0].type, "std_msgs/msg/String");
  int visited = 0;
  reader.forEach([&](const BagMessage&) {
    ++visited;
    return true;
  });
  EXPECT_EQ(visited, 1);
  EXPECT_EQ(reader.skipped(), 2U);
}

TEST_F(BagDir, ATruncatedBagIsRefusedNotCrashedOn) {
  const fs::path dir = root_ / "long";
  fs::path db;
  {
    BagWriter writer(dir);
    const auto t = writer.addTopic(named("/team1/robot1/gridgaze/ball", "gridgaze::BallModel"));
    const std::vector<std::uint8_t> blob(3000, 0x5A);
    for (int i = 0; i < 400; ++i) {
      writer.write(t, i, blob);
    }
    db = writer.databasePath();
  }
  // 400 rows of 3 kB: about 1.2 MB; cut it to a third, mid-page.
  const auto size = fs::file_size(db);
  ASSERT_GT(size, 1000000U);
  fs::resize_file(db, size / 3 + 100);
  std::string error;
  try {
    BagReader reader(dir);
    reader.forEach([](const BagMessage&) { return true; });
  } catch (const BagError& e) {
    error = e.what();
  }
  EXPECT_FALSE(error.empty()) << "a third of the bag read as if it were whole";
  std::cout << "truncated bag: " << error << "\n";
}

}  // namespace
}  // namespace gridgaze::bag
