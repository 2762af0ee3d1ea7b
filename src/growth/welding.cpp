#include "growth/welding.hpp"

#include <algorithm>
#include <map>
#include <vector>

namespace dustagg {

std::int32_t next_body_id(const SphereStore& s) {
  std::int32_t next = 0;
  for (const std::int32_t b : s.body) next = std::max(next, b + 1);
  return next;
}

rigid::BodyStore rebuild_bodies(SphereStore& s) {
  rigid::BodyStore bodies;
  std::map<std::int32_t, std::vector<std::size_t>> members;  // ascending ids, members in index order
  for (std::size_t i = 0; i < s.body.size(); ++i)
    if (s.body[i] >= 0) members[s.body[i]].push_back(i);
  if (members.empty()) return bodies;
  const std::vector<std::int32_t> ids = s.body;
  std::fill(s.body.begin(), s.body.end(), -1);  // BodyStore::add requires free spheres
  for (const auto& [id, list] : members) bodies.add(s, list);
  s.body = ids;
  return bodies;
}

}  // namespace dustagg
