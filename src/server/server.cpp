// SPDX-License-Identifier: Apache-2.0
#include "server/server.hpp"
#include "server/http_server.hpp"
#include "server/request_guards.hpp"

#include <pthread.h>
#include <signal.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <functional>
#include <system_error>
#include <thread>

#include <nlohmann/json.hpp>

#include "util/errors.hpp"
#include "planning/database.hpp"
#include "planning/listings.hpp"
#include "planning/planner.hpp"
#include "planning/report.hpp"
#include "planning/sources.hpp"
#include "util/data_paths.hpp"
#include "util/file.hpp"

namespace asmplan {

namespace {

using nlohmann::json;

// A request the server refuses: its HTTP status and the message the page shows.
struct HttpError : std::runtime_error {
    int status;
    HttpError(int s, const std::string& message) : std::runtime_error(message), status(s) {}
};

struct Job {
    std::uint64_t id = 0;
    bool plan = false;  // the whole plan (tools as given, task plan, program), not the solve alone
    std::string product, algorithm, objective;
    std::uint64_t seed = 1;
    double seconds = serve_default_seconds;
    std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
    std::optional<std::chrono::steady_clock::time_point> finished;  // set when the job ends (guarded by mutex)
    std::atomic<bool> stop{false};
    std::thread thread;

    std::mutex mutex;  // guards what follows
    std::string status = "running";  // running, done, failed
    std::uint64_t evaluations = 0;
    std::optional<double> best_cost;
    std::string error;
    json result;
    std::int64_t plan_id = 0;
};

class JobObserver : public Observer {
public:
    explicit JobObserver(Job& job) : job_(job) {}
    void on_improvement(const HistoryPoint& h) override {
        std::lock_guard lock(job_.mutex);
        job_.evaluations = h.evaluations;
        job_.best_cost = h.best_cost;
    }

private:
    Job& job_;
};

// A request's path or target as a message or the log quotes it: at most `max` bytes, then "...".
std::string excerpt(const std::string& text, std::size_t max) { return text.size() > max ? text.substr(0, max) + "..." : text; }

void send_json(HttpResponse& res, const json& body, int status = 200) {
    res.status = status;
    // Invalid UTF-8 from a request (a name, a path) is replaced rather than failing the answer.
    res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace), "application/json");
}

// The value of a JSON request field, checked.
std::string text_field(const json& body, const std::string& key, bool required, const std::string& fallback = "") {
    if (!body.contains(key)) {
        if (required) throw HttpError(400, fmt::format("'{}' is required", key));
        return fallback;
    }
    if (!body[key].is_string() || body[key].get<std::string>().size() > 200)
        throw HttpError(400, fmt::format("'{}' must be a string of at most 200 bytes", key));
    return body[key].get<std::string>();
}

double number_field(const json& body, const std::string& key, double fallback, double low, double high) {
    if (!body.contains(key)) return fallback;
    if (!body[key].is_number() || !std::isfinite(body[key].get<double>()) || body[key].get<double>() < low ||
        body[key].get<double>() > high)
        throw HttpError(400, fmt::format("'{}' must be a number in [{:g}, {:g}]", key, low, high));
    return body[key].get<double>();
}

// A path a route takes: exact, or ending in "{id}", 1 to 18 digits, which is the capture.
struct Route {
    std::string method;
    std::string path;
    std::function<void(const HttpRequest&, HttpResponse&)> handle;

    bool matches(const std::string& candidate, std::vector<std::string>& captures) const {
        const std::size_t hole = path.find("{id}");
        if (hole == std::string::npos) return candidate == path;
        if (candidate.compare(0, hole, path, 0, hole) != 0) return false;
        const std::string digits = candidate.substr(std::min(hole, candidate.size()));
        if (digits.empty() || digits.size() > 18 ||
            !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return false;
        captures = {digits};
        return true;
    }
};

class Service {
public:
    explicit Service(ServeOptions options) : options_(std::move(options)) {
        list_products(options_.db);  // refuses a missing or foreign file now, not per request
        page_ = read_text_file(default_data_dir() + "/web/serve.html");
        const auto page = [this](void (Service::*method)(const HttpRequest&, HttpResponse&)) {
            return [this, method](const HttpRequest& req, HttpResponse& res) { (this->*method)(req, res); };
        };
        routes_ = {
            {"GET", "/", [this](const HttpRequest&, HttpResponse& res) { res.set_content(page_, "text/html; charset=utf-8"); }},
            {"GET", "/api/products", [this](const HttpRequest&, HttpResponse& res) { products(res); }},
            {"GET", "/api/algorithms",
             [](const HttpRequest&, HttpResponse& res) {
                 json list = json::array({{{"id", "auto"}, {"name", describe_auto_algorithm()}, {"reference", ""}}});
                 for (const auto& s : algorithms()) list.push_back({{"id", s.id}, {"name", s.name}, {"reference", s.reference}});
                 send_json(res, list);
             }},
            {"GET", "/api/objectives",
             [](const HttpRequest&, HttpResponse& res) {
                 json list = json::array({{{"id", "auto"}, {"description", describe_auto_objective()}}});
                 for (const auto& p : objective_presets()) list.push_back({{"id", p.id}, {"description", p.description}});
                 send_json(res, list);
             }},
            {"GET", "/api/plans", page(&Service::plans)},
            {"GET", "/api/check", page(&Service::check)},
            {"POST", "/api/solve", [this](const HttpRequest& req, HttpResponse& res) { start(req, res, false); }},
            {"POST", "/api/plan", [this](const HttpRequest& req, HttpResponse& res) { start(req, res, true); }},
            {"GET", "/api/jobs/{id}", page(&Service::job)},
            {"DELETE", "/api/plans/{id}", page(&Service::remove_plan)},
            {"GET", "/report", page(&Service::report)},
            {"GET", "/compare", page(&Service::compare)},
        };
    }

    ~Service() { stop_all(); }

    void stop_all() {
        std::list<std::shared_ptr<Job>> jobs;
        {
            std::lock_guard lock(mutex_);
            for (auto& [id, job] : jobs_) {
                job->stop = true;
                jobs.push_back(job);
            }
        }
        for (auto& job : jobs)
            if (job->thread.joinable()) job->thread.join();
    }

    // Every request after the connection layer has read it whole: screened, then routed.
    void handle(HttpRequest& req, HttpResponse& res, const TrustedHosts& trusted, const std::string& token) {
        const Screening screening = screen_request(req, trusted, token);
        for (const auto& [name, value] : screening.headers) res.set_header(name, value);
        if (screening.status != 0) {
            send_json(res, {{"error", screening.message}}, screening.status);
            return;
        }
        const std::string method = req.method == "HEAD" ? "GET" : req.method;
        std::string allowed;
        for (const Route& route : routes_) {
            std::vector<std::string> captures;
            if (!route.matches(req.path, captures)) continue;
            if (route.method != method) {
                allowed += (allowed.empty() ? "" : ", ") + route.method + (route.method == "GET" ? ", HEAD" : "");
                continue;
            }
            req.matches = std::move(captures);
            guarded(res, [&] { route.handle(req, res); });
            return;
        }
        if (!allowed.empty()) {
            // A known path asked with another method is 405 with the methods it takes.
            res.set_header("Allow", allowed);
            send_json(res,
                      {{"error", fmt::format("{} takes {}, not {}", excerpt(req.path, 100), allowed, excerpt(req.method, 100))}},
                      405);
            return;
        }
        send_json(res, {{"error", fmt::format("no such page: {} {}", excerpt(req.method, 100), excerpt(req.path, 100))}}, 404);
    }

private:
    // How the server spells a field of a request (util/errors.hpp's FieldMessage): the JSON field.
    static std::string json_spelling(const std::string& field) { return "'" + field + "'"; }

    template <class F>
    void guarded(HttpResponse& res, F&& body) {
        try {
            body();
        } catch (const HttpError& e) {
            send_json(res, {{"error", e.what()}}, e.status);
        } catch (const RequestError& e) {
            send_json(res, {{"error", e.message().render(json_spelling)}}, 400);
        } catch (const InputError& e) {
            send_json(res, {{"error", e.what()}}, 400);
        } catch (const NoPlan& e) {
            // Well-formed, but nothing can be planned from it (a product that cannot be assembled).
            send_json(res, {{"error", e.message.empty() ? e.what() : e.message.render(json_spelling)}}, 422);
        } catch (const json::exception& e) {
            send_json(res, {{"error", fmt::format("malformed request: {}", e.what())}}, 400);
        }
    }

    Product load(const std::string& name) {
        if (!has_product(options_.db, name)) throw HttpError(404, fmt::format("no product named '{}' in {}", name, options_.db));
        return load_stored_product(options_.db, name);
    }

    void products(HttpResponse& res) { send_json(res, to_json(list_products(options_.db))); }

    std::vector<SavedPlan> saved(const std::string& product) {
        load(product);  // 404 for an unknown product
        return list_plans(options_.db, product);
    }

    void plans(const HttpRequest& req, HttpResponse& res) {
        if (!req.has_param("product")) throw HttpError(400, "'product' is required");
        send_json(res, to_json(saved(req.param("product"))));
    }

    void remove_plan(const HttpRequest& req, HttpResponse& res) {
        if (!req.has_param("product")) throw HttpError(400, "'product' is required");
        const std::string product = req.param("product");
        load(product);  // 404 for an unknown product
        const std::int64_t id = std::stoll(req.matches[0]);
        bool deleted = false;
        {
            std::lock_guard write(write_mutex_);
            deleted = delete_plan(options_.db, product, id);
        }
        if (!deleted) throw HttpError(404, fmt::format("product '{}' has no saved plan {}", product, id));
        send_json(res, {{"deleted", id}});
    }

    void check(const HttpRequest& req, HttpResponse& res) {
        if (!req.has_param("product")) throw HttpError(400, "'product' is required");
        send_json(res, to_json(check_report(load(req.param("product")))));
    }

    void start(const HttpRequest& req, HttpResponse& res, bool plan) {
        const json body = json::parse(req.body, nullptr, false);
        if (body.is_discarded() || !body.is_object()) throw HttpError(400, "the request body must be a JSON object");
        for (const auto& [key, v] : body.items())
            if (key != "product" && key != "algorithm" && key != "objective" && key != "seed" && key != "seconds")
                throw HttpError(400, fmt::format("unknown field '{}' (product, algorithm, objective, seed, seconds)", key.substr(0, 60)));
        auto job = std::make_shared<Job>();
        job->plan = plan;
        job->product = text_field(body, "product", true);
        job->algorithm = text_field(body, "algorithm", false, "auto");
        job->objective = text_field(body, "objective", false, "auto");
        job->seconds = number_field(body, "seconds", serve_default_seconds, 0.01, options_.max_seconds);
        job->seed = static_cast<std::uint64_t>(number_field(body, "seed", 1, 0, 9007199254740991.0));
        if (job->algorithm != "auto") find_algorithm(job->algorithm);  // an unknown id is an InputError naming the known ones
        // Admission before the product is loaded: a request beyond max_jobs costs no memory.
        Admission admitted(*this);
        // Checked here, so that a bad objective is this request's 400 and not a failed job.
        const CheckedProduct checked = check_product(load(job->product));
        make_objective(resolve_objective_spec(job->objective, checked.problem), checked.problem);
        // A plan needs the product's cell: its layout in the database, else the bundled one.
        std::optional<Workcell> cell;
        if (plan) cell = require_workcell(checked.product, "", ProductSource{"", options_.db, job->product});
        std::lock_guard lock(mutex_);
        job->id = ++last_id_;
        try {
            job->thread = std::thread([this, job, checked, cell] { run(*job, checked, cell); });
        } catch (const std::system_error&) {
            // No thread to be had (a process limit): this request fails, the job never existed.
            throw HttpError(503, "the server cannot start another thread now; try again later");
        }
        jobs_[job->id] = job;
        admitted.started();
        send_json(res, {{"job", job->id}}, 202);
    }

    // A place among the max_jobs running, held from before the product is loaded until the
    // job's thread has started (or the request has failed). Finished jobs are reaped first.
    class Admission {
    public:
        explicit Admission(Service& service) : service_(service) {
            std::lock_guard lock(service_.mutex_);
            service_.reap();
            int running = service_.pending_;
            for (const auto& [id, j] : service_.jobs_) {
                std::lock_guard job_lock(j->mutex);
                running += j->status == "running";
            }
            if (running >= service_.options_.max_jobs)
                throw HttpError(503, fmt::format("{} solves are running; try again when one ends", running));
            ++service_.pending_;
        }
        ~Admission() {
            if (counted_) {
                std::lock_guard lock(service_.mutex_);
                --service_.pending_;
            }
        }
        // The job is in jobs_ and counts as running itself. Called with mutex_ held.
        void started() {
            --service_.pending_;
            counted_ = false;
        }
        Admission(const Admission&) = delete;
        Admission& operator=(const Admission&) = delete;

    private:
        Service& service_;
        bool counted_ = true;
    };

    // Joins the threads of finished jobs and forgets all but the newest finished ones, so that
    // a long-running server holds a bounded number of threads and results. Called with mutex_.
    void reap() {
        std::vector<std::uint64_t> finished;
        for (auto& [id, job] : jobs_) {
            bool done = false;
            {
                std::lock_guard job_lock(job->mutex);
                done = job->status != "running";
            }
            if (!done) continue;
            // The thread has set its status and only returns now.
            if (job->thread.joinable()) job->thread.join();
            finished.push_back(id);
        }
        const std::size_t kept = static_cast<std::size_t>(serve_finished_jobs_kept);
        for (std::size_t k = 0; k + kept < finished.size(); ++k) jobs_.erase(finished[k]);  // ids ascend: oldest first
    }

    void run(Job& job, const CheckedProduct& checked, const std::optional<Workcell>& cell) {
        try {
            JobObserver observer(job);
            SolveRequest request;
            request.algorithm = job.algorithm;
            request.objective = job.objective;
            request.options.seed = job.seed;
            request.stop.max_seconds = job.seconds;
            request.stop.stop_now = &job.stop;
            request.observer = &observer;
            json result;
            std::optional<SavedPlan> record;
            std::uint64_t evaluations = 0;
            if (job.plan) {
                PlanRequest plan_request;
                plan_request.solve = request;
                plan_request.program.workcell = *cell;
                const PlanResult planned = plan(checked.product, plan_request);
                result = plan_result_to_json(planned);
                evaluations = planned.solve.result.evaluations;
                record = saved_plan(job.product, planned, {{"source", "serve"}, {"seconds", job.seconds}});
            } else {
                const SolveOutcome outcome = solve(checked.problem, request);
                result = to_json(checked.problem, outcome, false);
                evaluations = outcome.result.evaluations;
                if (outcome.feasible())
                    record = saved_plan(job.product, checked.problem, outcome, {{"source", "serve"}, {"seconds", job.seconds}});
            }
            std::int64_t plan_id = 0;
            if (record) {
                std::lock_guard write(write_mutex_);  // one writer at a time
                plan_id = save_plan(options_.db, *record);
            }
            std::lock_guard lock(job.mutex);
            job.result = std::move(result);
            job.plan_id = plan_id;
            job.evaluations = evaluations;
            job.status = "done";
            job.finished = std::chrono::steady_clock::now();
        } catch (const RequestError& e) {
            std::lock_guard lock(job.mutex);
            job.error = e.message().render(json_spelling);
            job.status = "failed";
            job.finished = std::chrono::steady_clock::now();
        } catch (const NoPlan& e) {
            std::lock_guard lock(job.mutex);
            job.error = e.message.empty() ? e.what() : e.message.render(json_spelling);
            job.status = "failed";
            job.finished = std::chrono::steady_clock::now();
        } catch (const std::exception& e) {
            std::lock_guard lock(job.mutex);
            job.error = e.what();
            job.status = "failed";
            job.finished = std::chrono::steady_clock::now();
        }
    }

    void job(const HttpRequest& req, HttpResponse& res) {
        std::shared_ptr<Job> job;
        {
            std::lock_guard lock(mutex_);
            const std::uint64_t id = std::stoull(req.matches[0]);
            const auto it = jobs_.find(id);
            if (it == jobs_.end())
                throw HttpError(404, id > 0 && id <= last_id_
                                         ? fmt::format("job {} has ended and is forgotten (the server keeps the last {} finished "
                                                       "jobs); its plan, if it found one, is saved",
                                                       id, serve_finished_jobs_kept)
                                         : fmt::format("no job {}", req.matches[0]));
            job = it->second;
        }
        std::lock_guard lock(job->mutex);
        // A finished job's time stays what it took.
        const double elapsed =
            std::chrono::duration<double>(job->finished.value_or(std::chrono::steady_clock::now()) - job->started).count();
        json j{{"job", job->id},
               {"kind", job->plan ? "plan" : "solve"},
               {"product", job->product},
               {"algorithm", job->algorithm},
               {"status", job->status},
               {"elapsed", elapsed},
               {"seconds", job->seconds},
               {"progress", job->status == "running" ? std::min(0.99, elapsed / job->seconds) : 1.0},
               {"evaluations", job->evaluations}};
        if (job->best_cost) j["best_cost"] = *job->best_cost;
        if (job->status == "done") {
            j["result"] = job->result;
            j["plan"] = job->plan_id;
        }
        if (job->status == "failed") j["error"] = job->error;
        send_json(res, j);
    }

    SavedPlan find_plan(const std::string& product, const std::string& id_text) {
        std::int64_t id = 0;
        try {
            std::size_t used = 0;
            id = std::stoll(id_text, &used);
            if (used != id_text.size()) throw std::invalid_argument(id_text);
        } catch (const std::exception&) {
            throw HttpError(400, fmt::format("'{}' is not a plan id", id_text.substr(0, 40)));
        }
        for (auto& p : saved(product))
            if (p.id == id) return p;
        throw HttpError(404, fmt::format("product '{}' has no saved plan {}", product, id));
    }

    // The request a page answers, as its footer names it.
    static std::string served_request(const HttpRequest& req) {
        return "asmplan serve: " + req.method + " " + excerpt(req.target, 200);
    }

    void report(const HttpRequest& req, HttpResponse& res) {
        if (!req.has_param("product") || !req.has_param("plan")) throw HttpError(400, "'product' and 'plan' are required");
        const std::string name = req.param("product");
        const SavedPlan plan = find_plan(name, req.param("plan"));
        const CheckedProduct checked = check_product(load(name));
        ReportRequest request;
        request.sequence = sequence_from_ids(checked.problem, plan.sequence);
        request.objective = plan.objective;
        ProductSource source{"", options_.db, name};
        request.workcell = find_workcell(checked.product, "", source);
        request.source = {fmt::format("{}, saved plan {}", describe_source(source), plan.id), served_request(req)};
        res.set_content(report_html(checked.problem, request), "text/html; charset=utf-8");
    }

    void compare(const HttpRequest& req, HttpResponse& res) {
        if (!req.has_param("product") || !req.has_param("plans")) throw HttpError(400, "'product' and 'plans' (ids, comma-separated) are required");
        const std::string name = req.param("product");
        std::vector<SavedPlan> chosen;
        std::string ids = req.param("plans");
        for (std::size_t at = 0; at <= ids.size();) {
            const std::size_t comma = std::min(ids.find(',', at), ids.size());
            chosen.push_back(find_plan(name, ids.substr(at, comma - at)));
            if (chosen.size() > 6) throw HttpError(400, "compare at most 6 plans at once");
            at = comma + 1;
        }
        const CheckedProduct checked = check_product(load(name));
        const ProductSource source{"", options_.db, name};
        res.set_content(saved_plans_html(name, checked.problem, chosen, find_workcell(checked.product, "", source),
                                         {describe_source(source), served_request(req)}),
                        "text/html; charset=utf-8");
    }

    ServeOptions options_;
    std::string page_;
    std::vector<Route> routes_;
    std::mutex mutex_;  // guards jobs_ and last_id_
    std::map<std::uint64_t, std::shared_ptr<Job>> jobs_;
    std::uint64_t last_id_ = 0;
    int pending_ = 0;  // admitted requests whose job has not started yet (guarded by mutex_)
    std::mutex write_mutex_;
};

}  // namespace

bool loopback_host(const std::string& host) {
    return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

int serve(const ServeOptions& options, std::ostream& out, std::ostream& err) {
    // SIGINT and SIGTERM are taken by the connection loop (server/http_server.hpp), which stops
    // the server: the threads started below inherit the mask and never see them.
    sigset_t signals;
    sigemptyset(&signals);
    sigaddset(&signals, SIGINT);
    sigaddset(&signals, SIGTERM);
    sigset_t previous;
    pthread_sigmask(SIG_BLOCK, &signals, &previous);
    struct Restore {
        sigset_t mask;
        ~Restore() { pthread_sigmask(SIG_SETMASK, &mask, nullptr); }
    } restore{previous};

    Service service(options);
    // Before the logger, which never writes the token: a log is read by more people than the token's owner.
    const std::string token = access_token(options.token_file, options.host);
    if (!loopback_host(options.host))
        err << fmt::format(
                   "asmplan: warning: listening on {}: every machine that can reach this one and has the access token can "
                   "run solves and read the database's products and plans; the connection is not encrypted (docs/serve.md)\n",
                   options.host)
            << std::flush;
    HttpServerOptions http;
    http.host = options.host;
    http.port = options.port;
    http.default_headers = security_headers();
    HttpServer server(http);
    const int port = server.port();
    const TrustedHosts trusted = trusted_hosts(options.host, port);
    // One line per request on stderr: who, what, and the answer's status and size.
    std::mutex log_mutex;
    const auto logger = [&err, &log_mutex, &token](const HttpRequest& req, const HttpResponse& res) {
        std::string target = req.target;
        for (std::size_t at = token.empty() ? std::string::npos : target.find(token); at != std::string::npos;
             at = target.find(token, at))
            target.replace(at, token.size(), "(token)");
        target = excerpt(target, 200);
        std::lock_guard lock(log_mutex);
        err << fmt::format("{} \"{} {}\" {} {}\n", req.remote_addr, req.method, target, res.status, res.body.size())
            << std::flush;
    };
    const auto refusal = [](int status, const std::string& message) {
        HttpResponse res;
        send_json(res, {{"error", message}}, status);
        return res;
    };
    out << fmt::format("serving http://{}:{}/ (database {}; Ctrl-C stops)", options.host, port, options.db) << std::endl;
    if (!token.empty() && options.token_file.empty())
        out << fmt::format("access token {}: open http://{}:{}/?token={} once, and the browser keeps it", token, options.host,
                           port, token)
            << std::endl;
    else if (!token.empty()) out << fmt::format("access token: the one in {}", options.token_file) << std::endl;
    server.run([&](HttpRequest& req, HttpResponse& res) { service.handle(req, res, trusted, token); }, refusal, logger, signals);
    service.stop_all();
    out << "stopped" << std::endl;
    return 0;
}

}  // namespace asmplan
