#include "analysis/contact_network.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace crater {
namespace {

bool touches(double gap, double reach) { return gap <= kContactTolerance * reach; }

// Pairs by a sweep along x: after sorting the centres by x, disk i can touch only the disks
// that follow it within r_i + r_max (+ tolerance) in x.
std::vector<std::vector<std::uint32_t>> diskContacts(const DiskSet& d) {
  const std::size_t n = d.size();
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return d.x[a] < d.x[b]; });
  const double r_max = n ? *std::max_element(d.r.begin(), d.r.end()) : 0.0;
  std::vector<std::vector<std::uint32_t>> contacts(n);
  for (std::size_t a = 0; a < n; ++a) {
    const std::uint32_t i = order[a];
    const double reach_x = (d.r[i] + r_max) * (1.0 + kContactTolerance);
    for (std::size_t b = a + 1; b < n && d.x[order[b]] - d.x[i] <= reach_x; ++b) {
      const std::uint32_t j = order[b];
      const double reach = d.r[i] + d.r[j];
      if (touches(std::hypot(d.x[j] - d.x[i], d.y[j] - d.y[i]) - reach, reach)) {
        contacts[i].push_back(j);
        contacts[j].push_back(i);
      }
    }
  }
  return contacts;
}

int wallContacts(const DiskSet& d, std::size_t i, const BoxWalls& w) {
  const double r = d.r[i];
  return (w.left && touches(d.x[i] - r, r)) + (w.right && touches(w.width - d.x[i] - r, r)) +
         (w.bottom && touches(d.y[i] - r, r));
}

}  // namespace

ContactNetwork contactNetwork(const DiskSet& disks, const BoxWalls& walls) {
  ContactNetwork net;
  const std::size_t n = disks.size();
  net.contacts = diskContacts(disks);
  net.wall_contacts.resize(n);
  net.rattler.assign(n, 0);
  net.load_bearing_contacts.resize(n);
  std::vector<std::uint32_t> pending;
  for (std::size_t i = 0; i < n; ++i) {
    net.wall_contacts[i] = wallContacts(disks, i, walls);
    net.load_bearing_contacts[i] = static_cast<int>(net.contacts[i].size()) + net.wall_contacts[i];
    if (net.load_bearing_contacts[i] < 2) pending.push_back(static_cast<std::uint32_t>(i));
  }
  while (!pending.empty()) {
    const std::uint32_t i = pending.back();
    pending.pop_back();
    if (net.rattler[i]) continue;
    net.rattler[i] = 1;
    net.load_bearing_contacts[i] = 0;
    for (std::uint32_t j : net.contacts[i]) {
      if (net.rattler[j]) continue;
      if (--net.load_bearing_contacts[j] < 2) pending.push_back(j);
    }
  }
  return net;
}

}  // namespace crater
