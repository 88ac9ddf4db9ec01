// A small MCAP writer and reader (issue 14 item 4), written from the MCAP specification
// (foxglove/mcap website/docs/spec/index.md; byte layout summarised in
// shared/reference/logs-and-monitor.md sec. 1). No MCAP library exists in Debian 12.
//
// Layout written: Magic, Header, then Schema and Channel records as they are added (always
// before the first message on them), Metadata records, and messages in uncompressed Chunks
// (flushed at ~1 MiB and at close), each chunk followed by one Message Index per channel in it;
// Data End (CRC-32 of the data section); a summary of Schema, Channel, Statistics, Chunk Index
// and Metadata Index groups, Summary Offset records and the Footer (summary CRC). So both
// @mcap/core readers (stream and indexed) and Foxglove's indexed loader read the file. A crash
// leaves complete chunks readable by a stream reader (and `mcap recover`).
// The reader reads what the writer writes (and any unchunked or uncompressed-chunk file):
// schemas, channels, messages in file order, metadata. Compressed chunks are refused by name.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace turf::monitor {

/// A malformed, truncated or unwritable MCAP file; the message names the file and offset.
class McapError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// String-to-string metadata (channel metadata, Metadata records), sorted by key.
using McapMap = std::map<std::string, std::string>;

/// Writes one MCAP file. Not thread-safe (one owner).
class McapWriter {
 public:
  /// Opens `path` for writing (truncates); `library` goes into the Header. Throws McapError.
  McapWriter(const std::string& path, const std::string& library);
  /// Closes the file if close() was not called (errors are swallowed there).
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  /// Registers a schema (e.g. "foxglove.Grid", "jsonschema", the schema text); returns its id
  /// (1, 2, ...).
  std::uint16_t addSchema(const std::string& name, const std::string& encoding,
                          std::string_view data);
  /// Registers a channel on a schema (0: none); returns its id (1, 2, ...).
  std::uint16_t addChannel(std::uint16_t schema_id, const std::string& topic,
                           const std::string& message_encoding, const McapMap& metadata = {});
  /// Writes a Metadata record (e.g. the scenario and seed of a run).
  void addMetadata(const std::string& name, const McapMap& metadata);
  /// Appends a message; times in ns (the run's clock). Throws McapError for an unknown channel.
  void write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data);
  /// Flushes the last chunk, writes Data End, the summary and the Footer; closes the file.
  /// Throws McapError when writing fails. Idempotent.
  void close();
  /// Messages written so far.
  std::uint64_t messageCount() const { return message_count_; }
  /// Bytes written to the file so far (the open chunk not included).
  std::uint64_t bytesWritten() const { return offset_; }

 private:
  struct ChunkIndex;
  void put(std::string_view bytes);
  void flushChunk();

  std::string path_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;  // running CRC-32 of the data section (pre-conditioned form)
  std::vector<std::string> schema_records_, channel_records_;
  std::vector<std::pair<std::uint64_t, std::string>> metadata_index_;  // offset, record length
  std::vector<std::uint64_t> metadata_lengths_;
  std::vector<std::string> chunk_index_records_;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
  std::string chunk_;  // records of the open chunk
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_messages_;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::uint64_t start_ns_ = 0, end_ns_ = 0;
  std::uint64_t message_count_ = 0;
  std::uint32_t chunk_count_ = 0;
  std::map<std::uint16_t, std::uint32_t> sequence_;
  bool closed_ = false;
};

/// A schema read back.
struct McapSchema {
  std::uint16_t id = 0;  ///< schema id
  std::string name;      ///< e.g. "foxglove.CompressedImage"
  std::string encoding;  ///< e.g. "jsonschema"
  std::string data;      ///< schema text
};

/// A channel read back.
struct McapChannel {
  std::uint16_t id = 0;          ///< channel id
  std::uint16_t schema_id = 0;   ///< its schema (0: none)
  std::string topic;             ///< e.g. "/robot0/camera"
  std::string message_encoding;  ///< e.g. "json"
  McapMap metadata;              ///< its metadata
};

/// A message read back.
struct McapMessage {
  std::uint16_t channel_id = 0;   ///< its channel
  std::uint64_t log_time_ns = 0;  ///< log time
  std::string data;               ///< payload
};

/// Everything a file holds, messages in file order.
struct McapFile {
  std::string library;                            ///< Header library
  std::map<std::uint16_t, McapSchema> schemas;    ///< by id
  std::map<std::uint16_t, McapChannel> channels;  ///< by id
  std::vector<McapMessage> messages;              ///< in file order
  std::map<std::string, McapMap> metadata;        ///< Metadata records by name
  bool complete = false;  ///< Data End and Footer found (false: a truncated recording)

  /// The channel on `topic`, or null.
  const McapChannel* channel(const std::string& topic) const;
};

/// Reads a whole file. Throws McapError naming the file and byte offset for bad magic, a record
/// running past the end, a compressed chunk, a message on an unknown channel.
McapFile readMcap(const std::string& path);

/// CRC-32 (IEEE, zlib's crc32) of `bytes`, continuing from `crc` (0 to start).
std::uint32_t crc32(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace turf::monitor
