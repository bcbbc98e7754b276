#include "support/fit_writer.hpp"

#include "formats/fit_decoder.hpp"

namespace divenav::test {
namespace {

void put(std::string& out, std::uint64_t value, std::size_t size, bool big_endian) {
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t shift = 8 * (big_endian ? size - 1 - i : i);
    out.push_back(static_cast<char>((value >> shift) & 0xFF));
  }
}

}  // namespace

void FitWriter::define(std::uint8_t local, std::uint16_t global,
                       const std::vector<FitFieldSpec>& fields, bool big_endian,
                       std::uint8_t developer_bytes) {
  records_.push_back(static_cast<char>(0x40 | (developer_bytes ? 0x20 : 0) | local));
  records_.push_back(0);
  records_.push_back(big_endian ? 1 : 0);
  put(records_, global, 2, big_endian);
  records_.push_back(static_cast<char>(fields.size()));
  for (const FitFieldSpec& field : fields) {
    records_.push_back(static_cast<char>(field.number));
    records_.push_back(static_cast<char>(field.size));
    records_.push_back(static_cast<char>(field.base_type));
  }
  if (developer_bytes) {
    records_.push_back(1);  // one developer field: number 0, size, developer data index 0
    records_.push_back(0);
    records_.push_back(static_cast<char>(developer_bytes));
    records_.push_back(0);
  }
  locals_[local] = {fields, big_endian, developer_bytes};
}

void FitWriter::values(const Local& local, const std::vector<std::int64_t>& values) {
  for (std::size_t i = 0; i < local.fields.size(); ++i) {
    put(records_, static_cast<std::uint64_t>(values.at(i)), local.fields[i].size, local.big_endian);
  }
  records_.append(local.developer_bytes, '\x5A');
}

void FitWriter::data(std::uint8_t local, const std::vector<std::int64_t>& row) {
  records_.push_back(static_cast<char>(local));
  values(locals_[local], row);
}

void FitWriter::compressed(std::uint8_t local, std::uint8_t time_offset,
                           const std::vector<std::int64_t>& row) {
  records_.push_back(static_cast<char>(0x80 | (local << 5) | (time_offset & 0x1F)));
  values(locals_[local], row);
}

std::string FitWriter::file() const {
  std::string out;
  out.push_back(14);
  out.push_back(0x20);                  // protocol 2.0
  put(out, 2132, 2, false);             // profile version
  put(out, records_.size(), 4, false);  // data size
  out += ".FIT";
  put(out, fit_crc(out), 2, false);
  out += records_;
  put(out, fit_crc(out), 2, false);
  return out;
}

std::string crafted_dive(bool session_big_endian) {
  FitWriter fit;
  fit.define(0, 0, {{1, 2, 0x84}});  // file_id: manufacturer
  fit.data(0, {1});
  // record with its own timestamp, then compressed records (local 3) with a developer field.
  fit.define(2, 20, {{253, 4, 0x86}, {92, 4, 0x86}, {13, 1, 0x01}});
  fit.data(2, {kStartFit, 0, 20});
  fit.define(3, 20, {{92, 4, 0x86}, {13, 1, 0x01}}, false, 2);
  for (int k = 1; k <= 40; ++k) {
    const auto offset = static_cast<std::uint8_t>((kStartFit + k) & 0x1F);
    fit.compressed(3, offset, {k * 500, 18});  // 0.5 m per second down
  }
  fit.define(1, 18,
             {{253, 4, 0x86},
              {2, 4, 0x86},
              {7, 4, 0x86},
              {3, 4, 0x85},
              {4, 4, 0x85},
              {38, 4, 0x85},
              {39, 4, 0x85}},
             session_big_endian);
  fit.data(1, {kStartFit + 40, kStartFit, 40000, kLat, kLon, kLat + 1000, 0x7FFFFFFF});
  return fit.file();
}

}  // namespace divenav::test
