#pragma once
// The run's file writes on a thread of their own, in the order they were
// given, so that the steps do not wait for HDF5. Every HDF5 call of a run
// after its start goes through one queue: Debian's HDF5 is not built
// thread-safe, and one writer thread never calls it concurrently.
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace emps {

class IoQueue {
public:
    // background = false runs each job at once on the caller's thread.
    explicit IoQueue(bool background);
    // Waits for the jobs left; an error in one of them is logged.
    ~IoQueue();
    IoQueue(const IoQueue&) = delete;
    IoQueue& operator=(const IoQueue&) = delete;

    // Throws the error of an earlier job, if one failed.
    void submit(std::function<void()> job);
    // Returns when every job given so far is done; throws a job's error.
    void drain();

private:
    void work();
    void rethrow();
    std::mutex m_;
    std::condition_variable wake_, idle_;
    std::deque<std::function<void()>> jobs_;
    bool busy_ = false, stop_ = false;
    std::exception_ptr error_;
    std::thread thread_;
};

}  // namespace emps
