#include "app/io_queue.hpp"

#include <spdlog/spdlog.h>

namespace emps {

IoQueue::IoQueue(bool background) {
    if (background) thread_ = std::thread([this] { work(); });
}

IoQueue::~IoQueue() {
    if (!thread_.joinable()) return;
    {
        std::lock_guard lock(m_);
        stop_ = true;
    }
    wake_.notify_one();
    thread_.join();
    if (error_) {
        try {
            std::rethrow_exception(error_);
        } catch (const std::exception& e) {
            spdlog::error("writing the run's files: {}", e.what());
        }
    }
}

void IoQueue::rethrow() {
    if (!error_) return;
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
}

void IoQueue::submit(std::function<void()> job) {
    if (!thread_.joinable()) {
        job();
        return;
    }
    {
        std::lock_guard lock(m_);
        rethrow();
        jobs_.push_back(std::move(job));
    }
    wake_.notify_one();
}

void IoQueue::drain() {
    if (!thread_.joinable()) return;
    std::unique_lock lock(m_);
    idle_.wait(lock, [this] { return jobs_.empty() && !busy_; });
    rethrow();
}

// After a failed job the rest are dropped: they would write after a gap.
void IoQueue::work() {
    std::unique_lock lock(m_);
    for (;;) {
        wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
        if (jobs_.empty()) return;  // stop_ and nothing left
        std::function<void()> job = std::move(jobs_.front());
        jobs_.pop_front();
        busy_ = true;
        lock.unlock();
        std::exception_ptr failed;
        try {
            job();
        } catch (...) {
            failed = std::current_exception();
        }
        lock.lock();
        busy_ = false;
        if (failed && !error_) error_ = failed;
        if (error_) jobs_.clear();
        if (jobs_.empty()) idle_.notify_all();
    }
}

}  // namespace emps
