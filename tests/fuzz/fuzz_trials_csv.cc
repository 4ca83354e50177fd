// trials.csv as `trials merge` reads it (ReadTrialsCsv, FromCsv): false with
// "FILE:LINE: what", or rows that write back (ToCsv) to text that reads
// again to the same rows.

#include <sstream>

#include "fuzz_check.h"
#include "lynxstack/trials/trial_row.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lynxstack;
  std::istringstream in(fuzz::Text(data, size));
  std::vector<trials::TrialRow> rows;
  std::string why;
  if (!trials::ReadTrialsCsv(in, "fuzz.csv", &rows, &why)) {
    fuzz::Check(why.rfind("fuzz.csv", 0) == 0, "a reason that does not name the file");
    return 0;
  }
  for (const trials::TrialRow& r : rows) {
    const std::string line = trials::ToCsv(r);
    trials::TrialRow again;
    fuzz::Check(trials::FromCsv(line, &again, &why), "a row it wrote it cannot read");
    fuzz::Check(trials::ToCsv(again) == line, "a row that does not read back the same");
  }
  return 0;
}
