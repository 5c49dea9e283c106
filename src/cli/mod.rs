//! The command line: `seafast serve`, one subcommand per body endpoint (`analyze`,
//! `accelerations`, `limits`, `motion-statistics`, each `FILE|-`), `seafast openapi`.

mod table;

use std::io::{IsTerminal, Read};
use std::net::SocketAddr;
use std::process::ExitCode;
use std::time::Duration;

use axum::http::HeaderValue;
use clap::{Args, Parser, Subcommand};

use crate::api::error::ApiError;
use crate::api::validate::RequestCaps;
use crate::api::wire::{CargoSummaryOutput, Verdict};
use crate::api::{self, ApiConfig, Calculation, CorsOrigins, analyses};
use crate::server;

/// Direct calculation of the inertial loads and motion trends of heavy cargo on ships.
#[derive(Debug, Parser)]
#[command(name = "seafast", version, about)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Serve the HTTP API.
    ///
    /// Exit status: 0 after a shutdown that finished every request, 3 when the drain timeout
    /// cut requests off (the process still ends within the drain timeout and a second), 1 when
    /// it cannot start, 2 on invalid options.
    Serve(ServeArgs),
    /// Analyse a request (the body of POST /v1/analyses) and print the response.
    ///
    /// Exit status: 0 done, 1 an item fails (with --fail-on-trend; each is named on standard
    /// error), 2 invalid input (the problem document goes to standard error).
    Analyze(AnalyzeArgs),
    /// The specific force at points (the body of POST /v1/accelerations).
    ///
    /// Exit status: 0 done, 2 invalid input.
    Accelerations(BodyArgs),
    /// The wave-height limit and the devices needed (the body of POST /v1/limits).
    ///
    /// Exit status: 0 done, 2 invalid input.
    Limits(BodyArgs),
    /// The ship's twelve long-term motion statistics (the body of POST /v1/motion-statistics).
    ///
    /// Exit status: 0 done, 2 invalid input.
    MotionStatistics(BodyArgs),
    /// Print the OpenAPI document.
    Openapi,
}

#[derive(Debug, Args)]
struct LimitArgs {
    /// Most mass points in one request (and most per-point result rows).
    #[arg(long, env = "SEAFAST_MAX_MASS_POINTS", default_value_t = RequestCaps::default().max_mass_points)]
    max_mass_points: u64,
    /// Most per-point result rows (mass points × load-case extremes) in one request.
    #[arg(long, env = "SEAFAST_MAX_MASS_POINT_ROWS", default_value_t = RequestCaps::default().max_mass_point_rows)]
    max_mass_point_rows: u64,
    /// Most cargo items × load cases in one request.
    #[arg(long, env = "SEAFAST_MAX_EVALUATIONS", default_value_t = RequestCaps::default().max_evaluations)]
    max_evaluations: u64,
    /// Most work units in one request: (mass points, or 2500 per continuum box) × load-case extremes.
    #[arg(long, env = "SEAFAST_MAX_WORK_UNITS", default_value_t = RequestCaps::default().max_work_units)]
    max_work_units: u64,
    /// Most bytes of one answer, estimated from the request before any work (past it, 422).
    #[arg(long, env = "SEAFAST_MAX_ANSWER_BYTES", default_value_t = RequestCaps::default().max_answer_bytes)]
    max_answer_bytes: u64,
    /// Most cell responses in one request: Σ over its long-term spectral cases of cells (sea states × main headings) × responses (3 per point, or the 12 motion statistics).
    #[arg(long, env = "SEAFAST_MAX_SPECTRAL_CELL_RESPONSES", default_value_t = RequestCaps::default().max_spectral_cell_responses)]
    max_spectral_cell_responses: u64,
}

impl LimitArgs {
    fn limits(&self) -> RequestCaps {
        RequestCaps {
            max_mass_points: self.max_mass_points,
            max_mass_point_rows: self.max_mass_point_rows,
            max_evaluations: self.max_evaluations,
            max_work_units: self.max_work_units,
            max_answer_bytes: self.max_answer_bytes,
            max_spectral_cell_responses: self.max_spectral_cell_responses,
        }
    }
}

#[derive(Debug, Args)]
struct ServeArgs {
    /// Address and port to listen on.
    #[arg(long, env = "SEAFAST_LISTEN", default_value = "127.0.0.1:8080")]
    listen: SocketAddr,
    /// Largest accepted request body, in bytes (larger: 413).
    #[arg(long, env = "SEAFAST_BODY_LIMIT_BYTES", default_value_t = ApiConfig::default().body_limit_bytes)]
    body_limit_bytes: usize,
    /// Browser origins allowed to call the API, comma-separated; `*` allows any. Default none.
    #[arg(long, env = "SEAFAST_CORS_ALLOWED_ORIGINS", value_delimiter = ',')]
    cors_allowed_origins: Vec<String>,
    /// Most calculations running at once (default twice the cores).
    #[arg(long, env = "SEAFAST_MAX_IN_FLIGHT", default_value_t = ApiConfig::default_max_in_flight())]
    max_in_flight: usize,
    /// Most requests waiting for a calculation place; past it, 503 with Retry-After.
    #[arg(long, env = "SEAFAST_MAX_QUEUE", default_value_t = ApiConfig::default().max_queue)]
    max_queue: usize,
    /// Time limit of one request, in s (body reading included); past it, 503 (408 while reading).
    #[arg(long, env = "SEAFAST_REQUEST_TIMEOUT_S", default_value_t = 10.0)]
    request_timeout_s: f64,
    /// How long to finish the requests in flight after SIGTERM or SIGINT, in s.
    #[arg(long, env = "SEAFAST_DRAIN_TIMEOUT_S", default_value_t = 30.0)]
    drain_timeout_s: f64,
    /// Time for the headers of each request, in s; also the longest a connection may idle.
    #[arg(long, env = "SEAFAST_HEADER_READ_TIMEOUT_S", default_value_t = 10.0)]
    header_read_timeout_s: f64,
    /// Longest a connection may go without a byte of its answer written, in s (a client that
    /// stopped reading); past it the connection is cut and the answer freed.
    #[arg(long, env = "SEAFAST_WRITE_STALL_TIMEOUT_S", default_value_t = 30.0)]
    write_stall_timeout_s: f64,
    /// Connections served at once (lowered to fit the open-files limit); more wait unaccepted.
    #[arg(long, env = "SEAFAST_MAX_CONNECTIONS", default_value_t = 1024)]
    max_connections: usize,
    /// Most bytes of answers held at once, from before their calculation until their client
    /// has read them (at least --max-answer-bytes); past it new calculations wait.
    #[arg(long, env = "SEAFAST_MAX_HELD_ANSWER_BYTES", default_value_t = ApiConfig::default().max_held_answer_bytes)]
    max_held_answer_bytes: u64,
    /// Most bytes of request bodies held at once beyond the first 64 KiB of each (at least
    /// --body-limit-bytes); past it bodies wait before they are read.
    #[arg(long, env = "SEAFAST_MAX_HELD_BODY_BYTES", default_value_t = ApiConfig::default().max_held_body_bytes)]
    max_held_body_bytes: u64,
    #[command(flatten)]
    limits: LimitArgs,
}

/// What a body command prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Format {
    /// The response, as the API gives it.
    Json,
    /// A summary for a person: one row per item (or point).
    Table,
}

#[derive(Debug, Args)]
struct BodyArgs {
    /// The request file, or `-` for standard input.
    file: String,
    /// `json`: the response as the API gives it; `table`: a summary for a person.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
    #[command(flatten)]
    limits: LimitArgs,
}

#[derive(Debug, Args)]
struct AnalyzeArgs {
    #[command(flatten)]
    body: BodyArgs,
    /// Exit with status 1 when any cargo item's verdict is fail, naming each on standard error.
    #[arg(long)]
    fail_on_trend: bool,
}

/// Parses the command line and runs it.
pub fn run() -> ExitCode {
    match Cli::parse().command {
        Command::Serve(args) => serve(args),
        Command::Analyze(args) => analyze(&args),
        Command::Accelerations(args) => {
            answer(&args, api::accelerations::run, table::accelerations)
                .map_or_else(|code| code, |_| ExitCode::SUCCESS)
        }
        Command::Limits(args) => answer(&args, api::limits::run, table::limits)
            .map_or_else(|code| code, |_| ExitCode::SUCCESS),
        Command::MotionStatistics(args) => {
            answer(&args, api::motion_statistics::run, table::motion_statistics)
                .map_or_else(|code| code, |_| ExitCode::SUCCESS)
        }
        Command::Openapi => match write_stdout(&api::openapi::document_text()) {
            Ok(()) => ExitCode::SUCCESS,
            Err(code) => code,
        },
    }
}

fn cors_origins(origins: &[String]) -> Result<CorsOrigins, String> {
    let origins: Vec<&str> = origins
        .iter()
        .map(|origin| origin.trim())
        .filter(|origin| !origin.is_empty())
        .collect();
    if origins.is_empty() {
        return Ok(CorsOrigins::None);
    }
    if origins.contains(&"*") {
        return Ok(CorsOrigins::Any);
    }
    origins
        .iter()
        .map(|origin| {
            HeaderValue::from_str(origin).map_err(|_| format!("invalid CORS origin {origin:?}"))
        })
        .collect::<Result<Vec<_>, _>>()
        .map(CorsOrigins::List)
}

fn serve(args: ServeArgs) -> ExitCode {
    let filter = tracing_subscriber::EnvFilter::try_from_default_env()
        .unwrap_or_else(|_| tracing_subscriber::EnvFilter::new("info,tower_http=info"));
    // Colour codes only for a person at a terminal, never into a log file or a pipe.
    let logs = tracing_subscriber::fmt()
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal())
        .with_env_filter(filter);
    // One JSON object per line for log collectors; readable text otherwise.
    if std::env::var("SEAFAST_LOG_FORMAT").is_ok_and(|format| format == "json") {
        logs.json().init();
    } else {
        logs.init();
    }
    let cors_origins = match cors_origins(&args.cors_allowed_origins) {
        Ok(origins) => origins,
        Err(message) => {
            eprintln!("seafast: {message}");
            return ExitCode::from(2);
        }
    };
    let seconds = |name: &str, value: f64| {
        if value.is_finite() && value > 0.0 && value <= 86_400.0 {
            Ok(Duration::from_secs_f64(value))
        } else {
            Err(format!(
                "{name} must be greater than 0 and at most 86400 seconds"
            ))
        }
    };
    let timeouts = [
        seconds("--request-timeout-s", args.request_timeout_s),
        seconds("--drain-timeout-s", args.drain_timeout_s),
        seconds("--header-read-timeout-s", args.header_read_timeout_s),
        seconds("--write-stall-timeout-s", args.write_stall_timeout_s),
    ];
    let [
        request_timeout,
        drain_timeout,
        header_read_timeout,
        write_stall_timeout,
    ] = match timeouts {
        [Ok(request), Ok(drain), Ok(header), Ok(stall)] => [request, drain, header, stall],
        // Every bad option at once, as for a request.
        rejected => {
            for message in rejected.into_iter().filter_map(Result::err) {
                eprintln!("seafast: {message}");
            }
            return ExitCode::from(2);
        }
    };
    let config = ApiConfig {
        body_limit_bytes: args.body_limit_bytes,
        limits: args.limits.limits(),
        cors_origins,
        max_in_flight: args.max_in_flight,
        max_queue: args.max_queue,
        request_timeout,
        max_held_answer_bytes: args.max_held_answer_bytes,
        max_held_body_bytes: args.max_held_body_bytes,
    };
    return_large_buffers_to_the_system();
    let runtime = match tokio::runtime::Runtime::new() {
        Ok(runtime) => runtime,
        Err(error) => {
            eprintln!("seafast: cannot start the runtime: {error}");
            return ExitCode::FAILURE;
        }
    };
    let limits = server::ConnectionLimits {
        header_read_timeout,
        max_connections: connections_within_open_files(args.max_connections),
        drain_timeout,
        write_stall_timeout,
    };
    let served = runtime.block_on(listen(args.listen, &config, limits));
    // Blocking calculations are not waited for past a second: they have been told to stop.
    runtime.shutdown_timeout(Duration::from_secs(1));
    match served {
        Ok(true) => ExitCode::SUCCESS,
        // An operator's supervisor should know that requests were cut off.
        Ok(false) => ExitCode::from(3),
        Err(error) => {
            eprintln!("seafast: {error}");
            ExitCode::FAILURE
        }
    }
}

/// Descriptors kept free of connections: the listener, logs, and the files a request reads.
const SPARE_DESCRIPTORS: u64 = 64;

/// `wanted` connections, or fewer if the open-files limit cannot hold them and the overflow
/// places. The soft limit is raised to the hard one first (often 1024 → 1 048 576), and both
/// steps are logged, so that an operator sees the limit the service runs with.
fn connections_within_open_files(wanted: usize) -> usize {
    let Some(open_files) = raise_open_files_limit() else {
        return wanted;
    };
    let room = open_files.saturating_sub(SPARE_DESCRIPTORS + server::OVERFLOW_CONNECTIONS as u64);
    let allowed = usize::try_from(room).unwrap_or(usize::MAX).max(1);
    if allowed < wanted {
        tracing::warn!(
            wanted,
            allowed,
            open_files,
            "fewer connections than asked: the open-files limit cannot hold them"
        );
        allowed
    } else {
        wanted
    }
}

/// Raises the soft limit of open files to the hard one; the limit in force, if known.
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn raise_open_files_limit() -> Option<u64> {
    let mut limit = libc::rlimit {
        rlim_cur: 0,
        rlim_max: 0,
    };
    // SAFETY: getrlimit and setrlimit only read and write the struct passed to them.
    if unsafe { libc::getrlimit(libc::RLIMIT_NOFILE, &mut limit) } != 0 {
        return None;
    }
    if limit.rlim_cur < limit.rlim_max {
        let raised = libc::rlimit {
            rlim_cur: limit.rlim_max,
            rlim_max: limit.rlim_max,
        };
        // SAFETY: as above.
        if unsafe { libc::setrlimit(libc::RLIMIT_NOFILE, &raised) } == 0 {
            tracing::info!(
                from = limit.rlim_cur,
                to = raised.rlim_cur,
                "open-files limit raised to the hard limit"
            );
            return Some(raised.rlim_cur);
        }
    }
    Some(limit.rlim_cur)
}

/// Elsewhere the limit is left as it is.
#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn raise_open_files_limit() -> Option<u64> {
    None
}

/// Has glibc's allocator map every block of 128 KiB or more on its own and unmap it when freed.
///
/// By default glibc raises that threshold to the size of the largest block freed so far, so
/// after one large answer (a 200-item analysis writes about 9 MB) such blocks come from the
/// per-thread heaps, which keep them: the peak resident memory under load then grows with the
/// number of threads times the largest answer. The fixed threshold costs a few page faults per
/// large answer (measured in `docs/performance.md`, "Memory").
#[cfg(all(target_os = "linux", target_env = "gnu"))]
fn return_large_buffers_to_the_system() {
    const THRESHOLD_BYTES: libc::c_int = 128 * 1024;
    // SAFETY: mallopt only sets an allocator parameter; it is called before any thread starts.
    let accepted = unsafe { libc::mallopt(libc::M_MMAP_THRESHOLD, THRESHOLD_BYTES) };
    if accepted == 0 {
        tracing::warn!("the allocator refused a fixed mmap threshold; peak memory may be higher");
    }
}

/// Other allocators need no such setting.
#[cfg(not(all(target_os = "linux", target_env = "gnu")))]
fn return_large_buffers_to_the_system() {}

/// Serves until a shutdown signal, then finishes the requests in flight for at most the drain
/// timeout; whether every request finished.
async fn listen(
    address: SocketAddr,
    config: &ApiConfig,
    limits: server::ConnectionLimits,
) -> std::io::Result<bool> {
    let listener = tokio::net::TcpListener::bind(address).await?;
    let address = listener.local_addr()?;
    tracing::info!("listening on http://{address} — docs at http://{address}/docs/");
    let state = api::AppState::new(config);
    let gate = state.gate.clone();
    let metrics = state.metrics.clone();
    let drain_timeout = limits.drain_timeout;
    Ok(server::serve(
        listener,
        api::router_with(state),
        metrics,
        limits,
        shutdown_signal(),
        move || {
            // The calculations still running stop at their next poll; the runtime gives them
            // a second (`serve`), so the process ends within the drain time and a second.
            gate.stop_all();
            tracing::warn!(
                ?drain_timeout,
                "drain timeout: requests in flight were cut off"
            );
        },
    )
    .await)
}

/// Resolves on Ctrl-C or SIGTERM, so that requests in flight are finished before exit.
async fn shutdown_signal() {
    let interrupt = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let terminate = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut signal) => {
                signal.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let terminate = std::future::pending::<()>();
    tokio::select! {
        () = interrupt => {},
        () = terminate => {},
    }
    tracing::info!("shutting down: finishing requests in flight");
}

/// Reads the request of `args`, answers it with `run` and prints the answer in the chosen
/// format; the answer, or the exit status of the failure.
fn answer<R: serde::Serialize>(
    args: &BodyArgs,
    run: impl Fn(&[u8], &Calculation<'_>) -> Result<R, ApiError>,
    table: impl Fn(&R) -> String,
) -> Result<R, ExitCode> {
    let body = read_input(&args.file).map_err(|error| {
        eprintln!("seafast: cannot read {}: {error}", args.file);
        ExitCode::from(2)
    })?;
    // A command line has nobody to leave, no deadline and no other request to share memory
    // with: it runs to the end.
    let caps = args.limits.limits();
    let response = run(&body, &Calculation::standalone(&caps)).map_err(|error| {
        eprintln!("{}", error.problem_text());
        ExitCode::from(2)
    })?;
    let text = match args.format {
        Format::Json => {
            let mut text = serde_json::to_string_pretty(&response).map_err(|error| {
                eprintln!("seafast: cannot write the response: {error}");
                ExitCode::FAILURE
            })?;
            text.push('\n');
            text
        }
        Format::Table => table(&response),
    };
    write_stdout(&text)?;
    Ok(response)
}

/// Writes `text` to standard output. A reader that stops early (`| head`) closes the pipe:
/// that ends the command quietly with status 0, as for any Unix filter; any other write
/// error is exit status 2.
fn write_stdout(text: &str) -> Result<(), ExitCode> {
    use std::io::Write;
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Ok(()) => Ok(()),
        Err(error) if error.kind() == std::io::ErrorKind::BrokenPipe => Err(ExitCode::SUCCESS),
        Err(error) => {
            eprintln!("seafast: cannot write the response: {error}");
            Err(ExitCode::from(2))
        }
    }
}

fn analyze(args: &AnalyzeArgs) -> ExitCode {
    let run = |body: &[u8], calculation: &Calculation<'_>| {
        analyses::run(body, calculation).map(|done| done.response)
    };
    let response = match answer(&args.body, run, table::analyses) {
        Ok(response) => response,
        Err(code) => return code,
    };
    let failing: Vec<_> = response
        .summary
        .iter()
        .filter(|summary| summary.verdict == Verdict::Fail)
        .collect();
    if args.fail_on_trend && !failing.is_empty() {
        for summary in failing {
            eprintln!("seafast: {}", failure_line(summary));
        }
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}

/// One line on why a cargo item fails: its governing trend or check, where, and how much.
fn failure_line(summary: &CargoSummaryOutput) -> String {
    let Some(governing) = &summary.governing else {
        return format!("cargo {:?} fails", summary.cargo_id);
    };
    let utilization = governing.utilization.map_or_else(
        || "no capacity".to_owned(),
        |value| format!("utilisation {value:.3}"),
    );
    format!(
        "cargo {:?} fails: {} ({}) in {:?}, demand {:.1} {} against capacity {:.1}, {utilization}",
        summary.cargo_id,
        json_name(&governing.trend),
        json_name(&governing.method),
        governing.label,
        governing.demand,
        json_name(&governing.unit),
        governing.capacity,
    )
}

/// The JSON name of a wire enum value (`slide_transverse`, `kN`).
pub(crate) fn json_name(value: &impl serde::Serialize) -> String {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::String(name)) => name,
        _ => String::new(),
    }
}

fn read_input(file: &str) -> std::io::Result<Vec<u8>> {
    if file == "-" {
        let mut body = Vec::new();
        std::io::stdin().read_to_end(&mut body)?;
        Ok(body)
    } else {
        std::fs::read(file)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cors_origins_parse_to_none_any_or_a_list() {
        assert_eq!(cors_origins(&[]), Ok(CorsOrigins::None));
        assert_eq!(cors_origins(&["*".into()]), Ok(CorsOrigins::Any));
        assert_eq!(
            cors_origins(&["http://localhost:3000".into(), " ".into()]),
            Ok(CorsOrigins::List(vec![HeaderValue::from_static(
                "http://localhost:3000"
            )]))
        );
        assert!(cors_origins(&["bad\norigin".into()]).is_err());
    }

    #[test]
    fn command_line_parses() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }
}
