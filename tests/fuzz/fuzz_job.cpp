// Fuzz target: the batch job expander (moorfarm batch JOB.yaml), seeded from jobs/ and
// tests/jobs/. The input is a job file beside jobs/; its first and last cases are read as the
// batch reads them (the farm with the case's overrides), as `batch --dry-run` does for all.
#include "batch/Job.hpp"
#include "fuzz/FuzzTarget.hpp"
#include "io/FarmReader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = moorfarm::fuzz::writeInput(data, size, "job.yaml");
  return moorfarm::fuzz::guarded([&] {
    const moorfarm::batch::Job job = moorfarm::batch::readJob(file);
    if (job.cases.empty()) return;
    for (const auto* c : {&job.cases.front(), &job.cases.back()}) {
      try {
        moorfarm::io::readFarm(job.farm, c->overrides, job.caseOrigin(c->index));
      } catch (const moorfarm::InputError&) {
        // one case refused says nothing about the other: read both
      }
    }
  });
}
