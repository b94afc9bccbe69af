// Reading a misspelt word as the lexicon's — see spelling.hpp.
#include "behaviors/spelling.hpp"

#include <algorithm>
#include <set>

namespace osm::behaviors {

bool one_slip(const std::string& a, const std::string& b) {
  if (a == b) return false;
  const std::size_t n = a.size(), m = b.size();
  if (n == m) {
    std::size_t first = 0;
    while (a[first] == b[first]) ++first;
    if (a.compare(first + 1, std::string::npos, b, first + 1) == 0) return true;  // one changed
    return first + 1 < n && a[first] == b[first + 1] && a[first + 1] == b[first] &&
           a.compare(first + 2, std::string::npos, b, first + 2) == 0;  // two swapped
  }
  if (n + 1 != m && m + 1 != n) return false;
  const std::string& shorter = n < m ? a : b;
  const std::string& longer = n < m ? b : a;
  std::size_t i = 0;
  while (i < shorter.size() && shorter[i] == longer[i]) ++i;
  return shorter.compare(i, std::string::npos, longer, i + 1) == 0;  // one left out or added
}

Spelling::Spelling(const Lexicon& lexicon) {
  std::set<std::string> seen;
  for (const LexicalEntry& e : lexicon.entries()) {
    if (e.words.size() != 1 || e.words.front().size() < 3) continue;
    if (seen.insert(e.words.front()).second) words_.push_back(e.words.front());
  }
}

std::vector<std::string> Spelling::known_words_for(const std::string& word) const {
  std::vector<std::string> out;
  if (word.size() < 3) return out;
  for (const std::string& known : words_) {
    if (known.front() != word.front() || !one_slip(word, known)) continue;
    // a three-letter word only by a swap ("teh") or a letter left out ("blu"): one letter
    // changed or added makes too many words
    if (word.size() == 3 && known.size() != 4 &&
        !std::is_permutation(word.begin(), word.end(), known.begin(), known.end())) {
      continue;
    }
    out.push_back(known);
  }
  return out;
}

}  // namespace osm::behaviors
