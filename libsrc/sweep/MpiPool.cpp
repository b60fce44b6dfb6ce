// Points run on MPI ranks: rank 0 schedules, every rank (rank 0 too) runs one point at a time.
#include "sweep/MpiPool.hpp"

#include <mpi.h>
#include <signal.h>
#include <sys/wait.h>

#include <sstream>
#include <thread>

#include "run/StopRequest.hpp"

namespace pendular::sweep {

namespace {

constexpr int jobTag = 1, stopTag = 2, interruptTag = 3, resultTag = 4;

void sendText(const std::string& text, int dest, int tag) {
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD);
}

std::string receiveText(int source, int tag, MPI_Status* status) {
    MPI_Status probe;
    MPI_Probe(source, tag, MPI_COMM_WORLD, &probe);
    int count = 0;
    MPI_Get_count(&probe, MPI_CHAR, &count);
    std::string text(static_cast<std::size_t>(count), '\0');
    MPI_Recv(text.data(), count, MPI_CHAR, probe.MPI_SOURCE, probe.MPI_TAG, MPI_COMM_WORLD, status);
    return text;
}

std::vector<std::string> lines(const std::string& text, std::size_t count) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (out.size() + 1 < count) {
        const auto nl = text.find('\n', start);
        if (nl == std::string::npos) break;
        out.push_back(text.substr(start, nl - start));
        start = nl + 1;
    }
    out.push_back(text.substr(std::min(start, text.size())));
    return out;
}

std::string encodeJob(const PointJob& j) {
    return std::to_string(j.task) + "\n" + j.solver + "\n" + (j.restart ? "1" : "0") + "\n" +
           j.directory.string();
}

}  // namespace

int MpiPool::rank() {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
}

int MpiPool::size() {
    int s = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &s);
    return s;
}

MpiPool::MpiPool() : busy_(static_cast<std::size_t>(size()), false) {}

int MpiPool::slots() const { return static_cast<int>(busy_.size()); }

int MpiPool::idle() const {
    int n = local_.idle();
    for (std::size_t r = 1; r < busy_.size(); ++r) n += busy_[r] ? 0 : 1;
    return n;
}

void MpiPool::start(const PointJob& job) {
    for (std::size_t r = 1; r < busy_.size(); ++r) {
        if (busy_[r]) continue;
        busy_[r] = true;
        remote_[static_cast<int>(r)] = job;
        started_[static_cast<int>(r)] = std::chrono::steady_clock::now();
        sendText(encodeJob(job), static_cast<int>(r), jobTag);
        return;
    }
    local_.start(job);  // rank 0's own slot last: it also has the table to write
}

std::optional<PointCompletion> MpiPool::wait(double timeoutSeconds) {
    const auto deadline = std::chrono::steady_clock::now() +
                          std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                              std::chrono::duration<double>(timeoutSeconds));
    while (true) {
        if (auto c = local_.wait(0.0)) return c;
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, resultTag, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
            MPI_Status got;
            const std::string text = receiveText(st.MPI_SOURCE, resultTag, &got);
            const auto f = lines(text, 4);  // task, status, wall time, message
            PointCompletion c;
            c.task = static_cast<std::size_t>(std::stoull(f[0]));
            const std::string status = f[1];
            c.outcome.status = status == "done"          ? PointOutcome::Status::done
                               : status == "interrupted" ? PointOutcome::Status::interrupted
                                                         : PointOutcome::Status::failed;
            c.outcome.wallTime = std::stod(f[2]);
            c.outcome.message = f.size() > 3 ? f[3] : "";
            busy_[static_cast<std::size_t>(got.MPI_SOURCE)] = false;
            remote_.erase(got.MPI_SOURCE);
            return c;
        }
        if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
}

void MpiPool::interrupt(int signal) {
    local_.interrupt(signal);
    for (const auto& [r, job] : remote_) {
        const int s = signal;
        MPI_Send(&s, 1, MPI_INT, r, interruptTag, MPI_COMM_WORLD);
    }
}

std::string MpiPool::describe() const { return std::to_string(slots()) + " MPI ranks"; }

void MpiPool::shutdown() {
    for (int r = 1; r < size(); ++r) MPI_Send(nullptr, 0, MPI_CHAR, r, stopTag, MPI_COMM_WORLD);
}

void MpiPool::serve() {
    run::StopRequest::install();
    while (true) {
        MPI_Status st;
        MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
        if (st.MPI_TAG == stopTag) {
            MPI_Recv(nullptr, 0, MPI_CHAR, 0, stopTag, MPI_COMM_WORLD, &st);
            return;
        }
        if (st.MPI_TAG == interruptTag) {  // nothing running: nothing to pass on
            int s = 0;
            MPI_Recv(&s, 1, MPI_INT, 0, interruptTag, MPI_COMM_WORLD, &st);
            continue;
        }
        MPI_Status got;
        const auto f = lines(receiveText(0, jobTag, &got), 4);  // task, solver, restart, dir
        const std::string task = f[0], solver = f[1];
        const bool restart = f[2] == "1";
        const std::filesystem::path dir = f[3];
        const auto start = std::chrono::steady_clock::now();
        const pid_t child = PointRunner::start(solver, dir, restart);
        bool passedOn = false;
        int status = 0;
        while (waitpid(child, &status, WNOHANG) != child) {
            int flag = 0;
            MPI_Status ist;
            MPI_Iprobe(0, interruptTag, MPI_COMM_WORLD, &flag, &ist);
            int signal = 0;
            if (flag) MPI_Recv(&signal, 1, MPI_INT, 0, interruptTag, MPI_COMM_WORLD, &ist);
            if (!signal && run::StopRequest::requested()) signal = run::StopRequest::signal();
            if (signal && !passedOn) {
                kill(child, signal);
                passedOn = true;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const auto o = PointRunner::outcome(status, dir, solver, wall);
        std::ostringstream reply;
        reply.precision(17);
        reply << task << "\n" << PointOutcome::text(o.status) << "\n" << wall << "\n" << o.message;
        sendText(reply.str(), 0, resultTag);
    }
}

}  // namespace pendular::sweep
