#include "formats/fit_decoder.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "io/input_error.hpp"

namespace divenav {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::uint8_t kTimestampField = 253;
constexpr std::uint8_t kStringType = 7;

struct FieldDefinition {
  std::uint8_t number = 0;
  std::uint8_t size = 0;
  std::uint8_t base_type = 0;
};

struct Definition {
  bool defined = false;
  bool big_endian = false;
  std::uint16_t global = 0;
  std::vector<FieldDefinition> fields;
  std::size_t developer_bytes = 0;
  std::size_t developer_fields = 0;
};

std::uint64_t read_unsigned(const unsigned char* p, std::size_t size, bool big_endian) {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t at = big_endian ? i : size - 1 - i;
    value = (value << 8) | p[at];
  }
  return value;
}

// Size of one element and whether it is signed, by FIT base type (low five bits).
struct BaseType {
  std::size_t size;
  bool is_signed;
  bool is_float;
  bool zero_invalid;  // the "z" types, whose invalid value is 0
};
BaseType base_type_of(std::uint8_t type) {
  switch (type & 0x1F) {
    case 1:
      return {1, true, false, false};
    case 3:
      return {2, true, false, false};
    case 5:
      return {4, true, false, false};
    case 8:
      return {4, false, true, false};
    case 9:
      return {8, false, true, false};
    case 14:
      return {8, true, false, false};
    case 4:
      return {2, false, false, false};
    case 6:
      return {4, false, false, false};
    case 15:
      return {8, false, false, false};
    case 10:
      return {1, false, false, true};
    case 11:
      return {2, false, false, true};
    case 12:
      return {4, false, false, true};
    case 16:
      return {8, false, false, true};
    default:
      return {1, false, false, false};  // enum, uint8, byte, string
  }
}

double decode_number(const unsigned char* p, const FieldDefinition& field, bool big_endian) {
  const BaseType type = base_type_of(field.base_type);
  if (field.size < type.size) return kNaN;
  const std::uint64_t raw = read_unsigned(p, type.size, big_endian);
  const std::uint64_t all_ones = type.size == 8 ? ~0ull : (1ull << (8 * type.size)) - 1;
  if (type.is_float) {
    if (raw == all_ones) return kNaN;
    if (type.size == 4) {
      const auto bits = static_cast<std::uint32_t>(raw);
      float value = 0.0f;
      std::memcpy(&value, &bits, 4);
      return value;
    }
    double value = 0.0;
    std::memcpy(&value, &raw, 8);
    return value;
  }
  if (type.zero_invalid) return raw == 0 ? kNaN : static_cast<double>(raw);
  if (type.is_signed) {
    const std::uint64_t invalid = all_ones >> 1;
    if (raw == invalid) return kNaN;
    const std::uint64_t sign = 1ull << (8 * type.size - 1);
    const std::int64_t value =
        (raw & sign) ? static_cast<std::int64_t>(raw | ~all_ones) : static_cast<std::int64_t>(raw);
    return static_cast<double>(value);
  }
  return raw == all_ones ? kNaN : static_cast<double>(raw);
}

class FitReader {
 public:
  FitReader(std::string_view bytes, std::string source,
            const std::function<void(const FitMessage&)>& handle)
      : bytes_(bytes), source_(std::move(source)), handle_(handle) {}
  FitSummary run();

 private:
  [[noreturn]] void fail(std::size_t offset, const std::string& what) const {
    throw InputError(source_, 0, 0, "byte offset " + std::to_string(offset) + ": " + what);
  }
  const unsigned char* take(std::size_t count, const char* what) {
    if (position_ + count > end_) {
      fail(position_, std::string("file cut short inside ") + what + " (" + std::to_string(count) +
                          " bytes needed, " + std::to_string(end_ - position_) + " left)");
    }
    const auto* p = reinterpret_cast<const unsigned char*>(bytes_.data() + position_);
    position_ += count;
    return p;
  }
  std::size_t read_header(std::size_t start);
  void read_definition(std::uint8_t header, std::size_t record_offset);
  void read_data(std::uint8_t local, std::size_t record_offset,
                 std::optional<std::uint32_t> compressed);

  std::string_view bytes_;
  std::string source_;
  const std::function<void(const FitMessage&)>& handle_;
  std::array<Definition, 16> definitions_{};
  std::size_t position_ = 0;
  std::size_t end_ = 0;
  std::uint32_t last_timestamp_ = 0;
  FitSummary summary_;
};

// Returns the offset just past the data records of the file starting at `start`.
std::size_t FitReader::read_header(std::size_t start) {
  position_ = start;
  end_ = bytes_.size();
  const unsigned char* size_byte = take(1, "the file header");
  const std::size_t header_size = size_byte[0];
  if (header_size != 12 && header_size != 14) {
    fail(start,
         "header size " + std::to_string(header_size) + " (a FIT header has 12 or 14 bytes)");
  }
  position_ = start;
  const unsigned char* header = take(header_size, "the file header");
  if (std::memcmp(header + 8, ".FIT", 4) != 0) fail(start + 8, "no '.FIT' signature");
  const std::size_t data_size = read_unsigned(header + 4, 4, false);
  if (header_size == 14) {
    const auto stored = static_cast<std::uint16_t>(read_unsigned(header + 12, 2, false));
    if (stored != 0 && stored != fit_crc(bytes_.substr(start, 12)))
      fail(start + 12, "header CRC does not match");
  }
  const std::size_t data_end = start + header_size + data_size;
  if (data_end + 2 > bytes_.size()) {
    fail(bytes_.size(), "file cut short: the header declares " + std::to_string(data_size) +
                            " data bytes and a CRC, the file ends " +
                            std::to_string(data_end + 2 - bytes_.size()) + " bytes early");
  }
  const auto stored = static_cast<std::uint16_t>(
      read_unsigned(reinterpret_cast<const unsigned char*>(bytes_.data() + data_end), 2, false));
  if (stored != fit_crc(bytes_.substr(start, data_end - start))) {
    fail(data_end, "file CRC does not match (the file is corrupted)");
  }
  end_ = data_end;
  return data_end;
}

void FitReader::read_definition(std::uint8_t header, std::size_t record_offset) {
  const unsigned char* fixed = take(5, "a definition message");
  Definition definition;
  definition.defined = true;
  if (fixed[1] > 1)
    fail(record_offset + 2, "architecture byte " + std::to_string(fixed[1]) + " (0 or 1)");
  definition.big_endian = fixed[1] == 1;
  definition.global =
      static_cast<std::uint16_t>(read_unsigned(fixed + 2, 2, definition.big_endian));
  const std::size_t count = fixed[4];
  const unsigned char* fields = take(3 * count, "field definitions");
  for (std::size_t i = 0; i < count; ++i) {
    const FieldDefinition field{fields[3 * i], fields[3 * i + 1], fields[3 * i + 2]};
    if (field.size == 0) fail(record_offset + 6 + 3 * i, "a field of size 0");
    definition.fields.push_back(field);
  }
  if (header & 0x20) {  // developer data follows
    const std::size_t developer_count = take(1, "developer field count")[0];
    const unsigned char* developer = take(3 * developer_count, "developer field definitions");
    for (std::size_t i = 0; i < developer_count; ++i)
      definition.developer_bytes += developer[3 * i + 1];
    definition.developer_fields = developer_count;
  }
  definitions_[header & 0x0F] = std::move(definition);
  ++summary_.definitions;
}

void FitReader::read_data(std::uint8_t local, std::size_t record_offset,
                          std::optional<std::uint32_t> compressed) {
  const Definition& definition = definitions_[local];
  if (!definition.defined) {
    fail(record_offset,
         "data message of local type " + std::to_string(local) + " before its definition");
  }
  FitMessage message;
  message.global = definition.global;
  message.offset = record_offset;
  message.timestamp = compressed;
  for (const FieldDefinition& field : definition.fields) {
    const unsigned char* p = take(field.size, "a data message");
    FitValue value{field.number, kNaN, {}};
    if ((field.base_type & 0x1F) == kStringType) {
      value.text.assign(reinterpret_cast<const char*>(p),
                        strnlen(reinterpret_cast<const char*>(p), field.size));
    } else {
      value.number = decode_number(p, field, definition.big_endian);
    }
    if (field.number == kTimestampField && !std::isnan(value.number)) {
      // FIT times are uint32 seconds; a field 253 of another type (sint64, float) may hold any
      // value, and converting one outside [0, 2^32) is undefined.
      if (!(value.number >= 0.0 && value.number <= 4294967295.0)) {
        fail(record_offset, "timestamp (field 253) " + std::to_string(value.number) +
                                " is not a FIT time (uint32 seconds)");
      }
      last_timestamp_ = static_cast<std::uint32_t>(value.number);
      message.timestamp = last_timestamp_;
    }
    message.values.push_back(std::move(value));
  }
  take(definition.developer_bytes, "developer fields");
  message.developer_fields = definition.developer_fields;
  summary_.developer_fields += definition.developer_fields;
  ++summary_.messages;
  handle_(message);
}

FitSummary FitReader::run() {
  std::size_t start = 0;
  while (start < bytes_.size()) {
    const std::size_t data_end = read_header(start);
    definitions_ = {};
    while (position_ < data_end) {
      const std::size_t record_offset = position_;
      const std::uint8_t header = take(1, "a record header")[0];
      if (header & 0x80) {  // compressed timestamp: 5-bit offset rolling over the last timestamp
        const std::uint32_t offset = header & 0x1F;
        std::uint32_t timestamp = (last_timestamp_ & ~0x1Fu) + offset;
        if (offset < (last_timestamp_ & 0x1Fu)) timestamp += 0x20;
        last_timestamp_ = timestamp;
        ++summary_.compressed_timestamps;
        read_data((header >> 5) & 0x03, record_offset, timestamp);
      } else if (header & 0x40) {
        read_definition(header, record_offset);
      } else {
        read_data(header & 0x0F, record_offset, std::nullopt);
      }
    }
    start = data_end + 2;
    if (start < bytes_.size()) ++summary_.chained_files;
  }
  return summary_;
}

}  // namespace

const FitValue* FitMessage::find(std::uint8_t field) const {
  for (const FitValue& value : values) {
    if (value.field == field) return &value;
  }
  return nullptr;
}

double FitMessage::number(std::uint8_t field) const {
  const FitValue* value = find(field);
  return value ? value->number : kNaN;
}

std::uint16_t fit_crc(std::string_view bytes, std::uint16_t crc) {
  static constexpr std::array<std::uint16_t, 16> kTable = {
      0x0000, 0xCC01, 0xD801, 0x1400, 0xF001, 0x3C00, 0x2800, 0xE401,
      0xA001, 0x6C00, 0x7800, 0xB401, 0x5000, 0x9C01, 0x8801, 0x4400};
  for (const char c : bytes) {
    const auto byte = static_cast<std::uint8_t>(c);
    std::uint16_t tmp = kTable[crc & 0xF];
    crc = static_cast<std::uint16_t>(((crc >> 4) & 0x0FFF) ^ tmp ^ kTable[byte & 0xF]);
    tmp = kTable[crc & 0xF];
    crc = static_cast<std::uint16_t>(((crc >> 4) & 0x0FFF) ^ tmp ^ kTable[(byte >> 4) & 0xF]);
  }
  return crc;
}

bool looks_like_fit(std::string_view head) {
  return head.size() >= 12 && (head[0] == 12 || head[0] == 14) && head.substr(8, 4) == ".FIT";
}

FitSummary decode_fit(std::string_view bytes, const std::string& source,
                      const std::function<void(const FitMessage&)>& handle) {
  if (bytes.empty()) throw InputError(source, 0, 0, "byte offset 0: empty file");
  return FitReader(bytes, source, handle).run();
}

}  // namespace divenav
