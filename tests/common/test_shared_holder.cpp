#include <minder/common/shared_holder.hpp>

#include <gtest/gtest.h>

#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

namespace {

using minder::common::SharedHolder;

TEST(SharedHolder, HoldsNothingUntilStoredAndThenWhatWasStored) {
  SharedHolder<int> holder;
  EXPECT_EQ(holder.load(), nullptr);
  auto five = std::make_shared<int>(5);
  holder.store(five);
  EXPECT_EQ(holder.load(), five);
  SharedHolder<const int> initialised{std::make_shared<const int>(7)};
  ASSERT_NE(initialised.load(), nullptr);
  EXPECT_EQ(*initialised.load(), 7);
}

TEST(SharedHolder, ExchangeReturnsThePointerItReplaced) {
  auto first = std::make_shared<int>(1);
  auto second = std::make_shared<int>(2);
  SharedHolder<int> holder{first};
  EXPECT_EQ(holder.exchange(second), first);
  EXPECT_EQ(holder.exchange(nullptr), second);
  EXPECT_EQ(holder.load(), nullptr);
}

TEST(SharedHolder, ALoadedCopyStaysValidAfterTheHolderReplacesIt) {
  SharedHolder<int> holder{std::make_shared<int>(1)};
  const auto loaded = holder.load();
  holder.store(std::make_shared<int>(2));
  ASSERT_NE(loaded, nullptr);
  EXPECT_EQ(*loaded, 1);
  EXPECT_EQ(loaded.use_count(), 1);  // the holder let go; the reader's copy owns it alone
  EXPECT_EQ(*holder.load(), 2);
}

// A pointee whose destructor loads the holder it was replaced in: were it destroyed under the
// holder's lock, that load would lock the mutex twice on one thread (a deadlock; ThreadSanitizer
// reports it as a double lock).
struct LoadsOnDestruction {
  using Seen = std::optional<const LoadsOnDestruction*>;  // what the holder held then
  LoadsOnDestruction(SharedHolder<LoadsOnDestruction>& h, Seen& s) : holder(h), seen(s) {}
  LoadsOnDestruction(const LoadsOnDestruction&) = delete;
  LoadsOnDestruction& operator=(const LoadsOnDestruction&) = delete;
  ~LoadsOnDestruction() { seen = holder.load().get(); }
  SharedHolder<LoadsOnDestruction>& holder;
  Seen& seen;
};

TEST(SharedHolder, DestroysTheReplacedPointeeOutsideItsLock) {
  SharedHolder<LoadsOnDestruction> holder;
  LoadsOnDestruction::Seen seen_by_store, seen_by_exchange;
  holder.store(std::make_shared<LoadsOnDestruction>(holder, seen_by_store));
  auto replacement = std::make_shared<LoadsOnDestruction>(holder, seen_by_exchange);
  holder.store(replacement);
  ASSERT_TRUE(seen_by_store.has_value());
  EXPECT_EQ(*seen_by_store, replacement.get());  // it saw its successor already in place
  static_cast<void>(holder.exchange(nullptr));
  replacement.reset();
  ASSERT_TRUE(seen_by_exchange.has_value());
  EXPECT_EQ(*seen_by_exchange, nullptr);
}

// What the writers publish: both fields are written before the store, so a reader that sees one
// half without the other saw a pointee whose construction had not reached it.
struct Snapshot {
  static inline std::atomic<int> alive{0};
  explicit Snapshot(int v) : value(v), twice(2 * v) { alive.fetch_add(1); }
  Snapshot(const Snapshot&) = delete;
  Snapshot& operator=(const Snapshot&) = delete;
  ~Snapshot() { alive.fetch_sub(1); }
  int value;
  int twice;
};

// Readers and a writer at once (run under ThreadSanitizer by scripts/sanitizers.sh): every loaded
// pointee is whole, each reader sees the values in the order they were stored, exchange() hands
// back the pointer stored before, and every replaced pointee is destroyed exactly once.
TEST(SharedHolder, ConcurrentLoadsAndStoresSeeWholePointeesInStoreOrder) {
  constexpr int kStores = 20000;
  constexpr int kReaders = 3;
  {
    SharedHolder<const Snapshot> holder{std::make_shared<const Snapshot>(0)};
    std::atomic<bool> done{false};
    std::atomic<int> torn{0}, out_of_order{0};
    std::vector<std::thread> readers;
    for (int r = 0; r < kReaders; ++r) {
      readers.emplace_back([&] {
        int last = 0;
        while (!done.load()) {
          const auto s = holder.load();
          if (s->twice != 2 * s->value) torn.fetch_add(1);
          if (s->value < last) out_of_order.fetch_add(1);
          last = s->value;
        }
      });
    }
    int replaced_wrong = 0;
    for (int i = 1; i <= kStores; ++i) {  // stores and exchanges alternately
      auto next = std::make_shared<const Snapshot>(i);
      if (i % 2 == 0) {
        holder.store(std::move(next));
      } else if (holder.exchange(std::move(next))->value != i - 1) {
        ++replaced_wrong;
      }
    }
    done.store(true);
    for (auto& t : readers) t.join();
    EXPECT_EQ(replaced_wrong, 0);
    EXPECT_EQ(torn.load(), 0);
    EXPECT_EQ(out_of_order.load(), 0);
    EXPECT_EQ(holder.load()->value, kStores);
    EXPECT_EQ(Snapshot::alive.load(), 1);  // only the one held
  }
  EXPECT_EQ(Snapshot::alive.load(), 0);
}

}  // namespace
