#include <minder/core/recognize/vote.hpp>

#include <algorithm>
#include <stdexcept>

namespace minder::core::recognize {

IdentityVote::IdentityVote(VoteParams params) : params_(params) {
  if (params_.window < 1 || params_.min_votes < 1 || params_.min_votes > params_.window)
    throw std::invalid_argument("vote: need 1 <= min_votes <= window");
  if (!(params_.unname_ratio >= 1.0)) throw std::invalid_argument("vote: need unname_ratio >= 1");
}

int IdentityVote::count(const std::optional<std::int64_t>& who) const {
  return static_cast<int>(std::count(results_.begin(), results_.end(), who));
}

int IdentityVote::dissent() const {
  const auto agreeing = std::find(results_.rbegin(), results_.rend(), current_);
  return static_cast<int>(agreeing - results_.rbegin());
}

void IdentityVote::add(std::optional<std::int64_t> person) {
  results_.push_back(person);
  if (static_cast<int>(results_.size()) > params_.window) results_.pop_front();
  // The newest result is the only answer whose count grew, so it is the only challenger.
  if (person == current_) return;
  const int challenger = count(person);
  const double needed = (current_ && !person ? params_.unname_ratio : 1.0) * count(current_);
  if (challenger >= params_.min_votes && challenger > needed) current_ = person;
}

}  // namespace minder::core::recognize
