// MCAP writer and reader (see mcap.hpp). Spec: foxglove/mcap website/docs/spec/index.md.
// All integers little-endian; a record is opcode u8, content length u64, content.
#include "turf/monitor/mcap.hpp"

#include <array>
#include <fstream>
#include <iterator>

namespace turf::monitor {
namespace {

constexpr std::string_view kMagic{"\x89MCAP0\r\n", 8};
enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};
constexpr std::size_t kChunkTarget = 1 << 20;  // flush a chunk at ~1 MiB

template <typename T>
void putInt(std::string& out, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF));
}
void putStr(std::string& out, std::string_view s) {
  putInt<std::uint32_t>(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}
std::string mapBytes(const McapMap& m) {
  std::string entries;
  for (const auto& [k, v] : m) {
    putStr(entries, k);
    putStr(entries, v);
  }
  std::string out;
  putInt<std::uint32_t>(out, static_cast<std::uint32_t>(entries.size()));
  return out + entries;
}
std::string record(Op op, std::string_view content) {
  std::string r;
  r.push_back(static_cast<char>(op));
  putInt<std::uint64_t>(r, content.size());
  r.append(content);
  return r;
}

const std::array<std::uint32_t, 256>& crcTable() {
  static const std::array<std::uint32_t, 256> t = [] {
    std::array<std::uint32_t, 256> a{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      a[i] = c;
    }
    return a;
  }();
  return t;
}

}  // namespace

std::uint32_t crc32(std::string_view bytes, std::uint32_t crc) {
  const auto& t = crcTable();
  crc = ~crc;
  for (unsigned char b : bytes) crc = t[(crc ^ b) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

// ---------------------------------------------------------------- writer

McapWriter::McapWriter(const std::string& path, const std::string& library) : path_(path) {
  file_ = std::fopen(path.c_str(), "wb");
  if (!file_) throw McapError(path + ": cannot open for writing");
  put(kMagic);
  std::string h;
  putStr(h, "");  // profile: none (plain JSON channels)
  putStr(h, library);
  put(record(kHeader, h));
}

McapWriter::~McapWriter() {
  try {
    close();
  } catch (const McapError&) {
    // destructor: nothing to report to
  }
}

void McapWriter::put(std::string_view bytes) {
  if (closed_ || !file_) throw McapError(path_ + ": write after close");
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    throw McapError(path_ + ": write failed at byte " + std::to_string(offset_));
  data_crc_ = crc32(bytes, data_crc_);
  offset_ += bytes.size();
}

std::uint16_t McapWriter::addSchema(const std::string& name, const std::string& encoding,
                                    std::string_view data) {
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  std::string c;
  putInt<std::uint16_t>(c, id);
  putStr(c, name);
  putStr(c, encoding);
  putStr(c, data);
  schema_records_.push_back(record(kSchema, c));
  put(schema_records_.back());
  return id;
}

std::uint16_t McapWriter::addChannel(std::uint16_t schema_id, const std::string& topic,
                                     const std::string& message_encoding, const McapMap& metadata) {
  const auto id = static_cast<std::uint16_t>(channel_records_.size() + 1);
  std::string c;
  putInt<std::uint16_t>(c, id);
  putInt<std::uint16_t>(c, schema_id);
  putStr(c, topic);
  putStr(c, message_encoding);
  c += mapBytes(metadata);
  channel_records_.push_back(record(kChannel, c));
  put(channel_records_.back());
  channel_counts_[id] = 0;
  return id;
}

void McapWriter::addMetadata(const std::string& name, const McapMap& metadata) {
  std::string c;
  putStr(c, name);
  c += mapBytes(metadata);
  const std::string r = record(kMetadata, c);
  metadata_index_.push_back({offset_, name});
  metadata_lengths_.push_back(r.size());
  put(r);
}

void McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::string_view data) {
  if (closed_) throw McapError(path_ + ": write after close");
  if (!channel_counts_.count(channel_id))
    throw McapError(path_ + ": message on unknown channel " + std::to_string(channel_id));
  std::string c;
  putInt<std::uint16_t>(c, channel_id);
  putInt<std::uint32_t>(c, sequence_[channel_id]++);
  putInt<std::uint64_t>(c, log_time_ns);
  putInt<std::uint64_t>(c, log_time_ns);  // publish time = log time
  c.append(data);
  if (chunk_.empty()) chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
  chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  if (message_count_ == 0) start_ns_ = end_ns_ = log_time_ns;
  start_ns_ = std::min(start_ns_, log_time_ns);
  end_ns_ = std::max(end_ns_, log_time_ns);
  chunk_messages_[channel_id].push_back({log_time_ns, chunk_.size()});
  chunk_ += record(kMessage, c);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= kChunkTarget) flushChunk();
}

void McapWriter::flushChunk() {
  if (chunk_.empty()) return;
  const std::uint64_t chunk_start = offset_;
  std::string c;
  putInt<std::uint64_t>(c, chunk_start_ns_);
  putInt<std::uint64_t>(c, chunk_end_ns_);
  putInt<std::uint64_t>(c, chunk_.size());
  putInt<std::uint32_t>(c, crc32(chunk_));
  putStr(c, "");  // uncompressed
  putInt<std::uint64_t>(c, chunk_.size());
  c += chunk_;
  const std::string chunk_record = record(kChunk, c);
  put(chunk_record);
  // one Message Index per channel in the chunk; offsets into the chunk's records
  const std::uint64_t index_start = offset_;
  std::string offsets;  // Map<u16, u64> entries
  for (const auto& [channel, entries] : chunk_messages_) {
    std::string m;
    putInt<std::uint16_t>(m, channel);
    putInt<std::uint32_t>(m, static_cast<std::uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      putInt<std::uint64_t>(m, t);
      putInt<std::uint64_t>(m, off);
    }
    putInt<std::uint16_t>(offsets, channel);
    putInt<std::uint64_t>(offsets, offset_);
    put(record(kMessageIndex, m));
  }
  std::string ci;
  putInt<std::uint64_t>(ci, chunk_start_ns_);
  putInt<std::uint64_t>(ci, chunk_end_ns_);
  putInt<std::uint64_t>(ci, chunk_start);
  putInt<std::uint64_t>(ci, chunk_record.size());
  putInt<std::uint32_t>(ci, static_cast<std::uint32_t>(offsets.size()));
  ci += offsets;
  putInt<std::uint64_t>(ci, offset_ - index_start);
  putStr(ci, "");
  putInt<std::uint64_t>(ci, chunk_.size());  // compressed size = uncompressed size
  putInt<std::uint64_t>(ci, chunk_.size());
  chunk_index_records_.push_back(record(kChunkIndex, ci));
  ++chunk_count_;
  chunk_.clear();
  chunk_messages_.clear();
}

void McapWriter::close() {
  if (closed_ || !file_) return;
  flushChunk();
  std::string de;
  putInt<std::uint32_t>(de, data_crc_);
  put(record(kDataEnd, de));
  // summary: groups by opcode, then their offsets, then the footer
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::vector<std::tuple<Op, std::uint64_t, std::uint64_t>> groups;
  const auto group = [&](Op op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& r : records) summary += r;
    groups.emplace_back(op, start, summary_start + summary.size() - start);
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  std::string st;
  putInt<std::uint64_t>(st, message_count_);
  putInt<std::uint16_t>(st, static_cast<std::uint16_t>(schema_records_.size()));
  putInt<std::uint32_t>(st, static_cast<std::uint32_t>(channel_records_.size()));
  putInt<std::uint32_t>(st, 0);  // attachments
  putInt<std::uint32_t>(st, static_cast<std::uint32_t>(metadata_index_.size()));
  putInt<std::uint32_t>(st, chunk_count_);
  putInt<std::uint64_t>(st, start_ns_);
  putInt<std::uint64_t>(st, end_ns_);
  putInt<std::uint32_t>(st, static_cast<std::uint32_t>(channel_counts_.size() * 10));
  for (const auto& [id, n] : channel_counts_) {
    putInt<std::uint16_t>(st, id);
    putInt<std::uint64_t>(st, n);
  }
  group(kStatistics, {record(kStatistics, st)});
  group(kChunkIndex, chunk_index_records_);
  std::vector<std::string> mi;
  for (std::size_t i = 0; i < metadata_index_.size(); ++i) {
    std::string m;
    putInt<std::uint64_t>(m, metadata_index_[i].first);
    putInt<std::uint64_t>(m, metadata_lengths_[i]);
    putStr(m, metadata_index_[i].second);
    mi.push_back(record(kMetadataIndex, m));
  }
  group(kMetadataIndex, mi);
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [op, start, length] : groups) {
    std::string so;
    so.push_back(static_cast<char>(op));
    putInt<std::uint64_t>(so, start);
    putInt<std::uint64_t>(so, length);
    summary += record(kSummaryOffset, so);
  }
  // footer: the summary CRC covers the summary and the footer up to summary_offset_start
  std::string footer_head;
  footer_head.push_back(static_cast<char>(kFooter));
  putInt<std::uint64_t>(footer_head, 20);
  putInt<std::uint64_t>(footer_head, summary_start);
  putInt<std::uint64_t>(footer_head, summary_offset_start);
  const std::uint32_t summary_crc = crc32(footer_head, crc32(summary));
  put(summary);
  put(footer_head);
  std::string tail;
  putInt<std::uint32_t>(tail, summary_crc);
  put(tail);
  put(kMagic);
  closed_ = true;
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw McapError(path_ + ": close failed");
}

// ---------------------------------------------------------------- reader

namespace {

/// Bounds-checked little-endian reads over a byte range; errors name file and offset.
class Cursor {
 public:
  Cursor(std::string_view bytes, std::uint64_t base, const std::string& file)
      : b_(bytes), base_(base), file_(file) {}
  bool done() const { return pos_ >= b_.size(); }
  std::size_t pos() const { return pos_; }
  template <typename T>
  T num() {
    need(sizeof(T));
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i)
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(b_[pos_ + i])) << (8 * i);
    pos_ += sizeof(T);
    return static_cast<T>(v);
  }
  std::string_view bytes(std::uint64_t n) {
    need(n);
    std::string_view s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::string str() { return std::string(bytes(num<std::uint32_t>())); }
  McapMap map() {
    Cursor m(bytes(num<std::uint32_t>()), base_ + pos_, file_);
    McapMap out;
    while (!m.done()) {
      std::string k = m.str();
      out[k] = m.str();
    }
    return out;
  }
  std::string_view rest() { return bytes(b_.size() - pos_); }
  [[noreturn]] void fail(const std::string& what) const {
    throw McapError(file_ + ": " + what + " at byte " + std::to_string(base_ + pos_));
  }

 private:
  void need(std::uint64_t n) const {
    if (n > b_.size() - pos_) fail("record runs past the end");
  }
  std::string_view b_;
  std::size_t pos_ = 0;
  std::uint64_t base_;
  const std::string& file_;
};

void readRecords(Cursor& c, McapFile& f, bool in_chunk, const std::string& path) {
  while (!c.done()) {
    const auto op = c.num<std::uint8_t>();
    const auto len = c.num<std::uint64_t>();
    const std::size_t at = c.pos();
    Cursor r(c.bytes(len), at, path);
    switch (op) {
      case kHeader:
        r.str();
        f.library = r.str();
        break;
      case kSchema: {
        McapSchema s;
        s.id = r.num<std::uint16_t>();
        s.name = r.str();
        s.encoding = r.str();
        s.data = r.str();
        f.schemas[s.id] = s;
        break;
      }
      case kChannel: {
        McapChannel ch;
        ch.id = r.num<std::uint16_t>();
        ch.schema_id = r.num<std::uint16_t>();
        ch.topic = r.str();
        ch.message_encoding = r.str();
        ch.metadata = r.map();
        f.channels[ch.id] = ch;
        break;
      }
      case kMessage: {
        McapMessage m;
        m.channel_id = r.num<std::uint16_t>();
        r.num<std::uint32_t>();
        m.log_time_ns = r.num<std::uint64_t>();
        r.num<std::uint64_t>();
        m.data = std::string(r.rest());
        if (!f.channels.count(m.channel_id))
          r.fail("message on undefined channel " + std::to_string(m.channel_id));
        f.messages.push_back(std::move(m));
        break;
      }
      case kChunk: {
        if (in_chunk) r.fail("chunk inside a chunk");
        r.num<std::uint64_t>();
        r.num<std::uint64_t>();
        r.num<std::uint64_t>();
        r.num<std::uint32_t>();
        const std::string compression = r.str();
        if (!compression.empty()) r.fail("compressed chunk (" + compression + ") not supported");
        const auto n = r.num<std::uint64_t>();
        const std::size_t inner_at = at + r.pos();
        Cursor inner(r.bytes(n), inner_at, path);
        readRecords(inner, f, true, path);
        break;
      }
      case kMetadata: {
        std::string name = r.str();
        f.metadata[name] = r.map();
        break;
      }
      case kDataEnd:
        if (in_chunk) r.fail("data end inside a chunk");
        f.complete = true;  // the summary repeats schemas and channels: stop here
        return;
      default:
        break;  // indexes, statistics, attachments: not needed
    }
  }
}

}  // namespace

const McapChannel* McapFile::channel(const std::string& topic) const {
  for (const auto& [id, ch] : channels)
    if (ch.topic == topic) return &ch;
  return nullptr;
}

McapFile readMcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw McapError(path + ": cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (bytes.size() < kMagic.size() || std::string_view(bytes).substr(0, 8) != kMagic)
    throw McapError(path + ": not an MCAP file (bad magic at byte 0)");
  McapFile f;
  Cursor c(std::string_view(bytes).substr(8), 8, path);
  readRecords(c, f, false, path);
  if (f.complete &&
      (bytes.size() < 16 || std::string_view(bytes).substr(bytes.size() - 8) != kMagic))
    throw McapError(path + ": missing trailing magic at byte " + std::to_string(bytes.size()));
  return f;
}

}  // namespace turf::monitor
