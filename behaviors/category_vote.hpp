// thesis §4.7.2 "Categorization Processes": categories for planning and language are semi-stable.
// A categoriser votes over its recent observations: the first category is taken once it has
// been seen three times; a new one replaces it only when it holds `switch_share` of a full
// window. A label therefore holds through noise and changes when the evidence clearly has.
#pragma once
#include <algorithm>
#include <deque>
#include <optional>
#include <string>

namespace osm::behaviors {

class CategoryVote {
 public:
  CategoryVote(std::size_t window, double switch_share) : window_(window), share_(switch_share) {}

  // Counts an observation; returns the category when the settled one changes.
  std::optional<std::string> observe(const std::string& c) {
    recent_.push_back(c);
    if (recent_.size() > window_) recent_.pop_front();
    const auto count = static_cast<double>(std::count(recent_.begin(), recent_.end(), c));
    const bool first = current_.empty() && count >= 3;
    const bool changed = !current_.empty() && c != current_ && recent_.size() == window_ &&
                         count >= share_ * static_cast<double>(window_);
    if (!first && !changed) return std::nullopt;
    current_ = c;
    return current_;
  }
  const std::string& current() const { return current_; }

 private:
  std::size_t window_;
  double share_;
  std::deque<std::string> recent_;
  std::string current_;
};

}  // namespace osm::behaviors
