//! The listener over real sockets: idle and slow connections are cut, the connection cap holds
//! and a health check still gets through a flood of idle sockets.

use std::net::SocketAddr;
use std::time::{Duration, Instant};

use seafast::api::{ApiConfig, AppState, router_with};
use seafast::server::{ConnectionLimits, OVERFLOW_CONNECTIONS, serve};
use tokio::io::{AsyncReadExt, AsyncWriteExt};
use tokio::net::{TcpListener, TcpStream};

/// A server on a free loopback port with these limits, running until the test ends.
async fn server(header_read_timeout: Duration, max_connections: usize) -> SocketAddr {
    let listener = TcpListener::bind("127.0.0.1:0").await.unwrap();
    let address = listener.local_addr().unwrap();
    let limits = ConnectionLimits {
        header_read_timeout,
        max_connections,
        drain_timeout: Duration::from_secs(1),
        write_stall_timeout: Duration::from_millis(500),
    };
    // The listener counts into the router's own metrics, as `seafast serve` does.
    let state = AppState::new(&ApiConfig::default());
    let metrics = state.metrics.clone();
    tokio::spawn(serve(
        listener,
        router_with(state),
        metrics,
        limits,
        std::future::pending(),
        || {},
    ));
    address
}

/// Reads until the server closes the connection; how long that took, or None past `limit`.
async fn closed_within(stream: &mut TcpStream, limit: Duration) -> Option<Duration> {
    let started = Instant::now();
    let mut buffer = [0u8; 1024];
    loop {
        match tokio::time::timeout_at((started + limit).into(), stream.read(&mut buffer)).await {
            Err(_) => return None,
            Ok(Ok(0) | Err(_)) => return Some(started.elapsed()),
            Ok(Ok(_)) => {}
        }
    }
}

/// The status line of a GET of `path` on a new connection, within `limit`.
async fn get(address: SocketAddr, path: &str, limit: Duration) -> Option<String> {
    let answer = tokio::time::timeout(limit, get_body(address, path))
        .await
        .ok()?;
    Some(answer.lines().next().unwrap_or_default().to_owned())
}

#[tokio::test]
async fn idle_and_half_sent_headers_are_cut_at_the_header_read_timeout() {
    // axum::serve gave hyper no timer, so neither was ever cut (45–70 s observed, no end).
    let address = server(Duration::from_millis(300), 64).await;
    let mut idle = TcpStream::connect(address).await.unwrap();
    let mut partial = TcpStream::connect(address).await.unwrap();
    partial
        .write_all(b"POST /v1/analyses HTTP/1.1\r\nhost: x\r\n")
        .await
        .unwrap();
    for stream in [&mut idle, &mut partial] {
        let took = closed_within(stream, Duration::from_secs(3)).await;
        assert!(took.is_some(), "the connection was not cut within 3 s");
    }
}

#[tokio::test]
async fn a_kept_alive_connection_that_idles_is_cut_too() {
    let address = server(Duration::from_millis(300), 64).await;
    let mut stream = TcpStream::connect(address).await.unwrap();
    stream
        .write_all(b"GET /healthz HTTP/1.1\r\nhost: x\r\n\r\n")
        .await
        .unwrap();
    let mut first = [0u8; 12];
    stream.read_exact(&mut first).await.unwrap();
    assert_eq!(&first, b"HTTP/1.1 200");
    // No next request: the wait for its headers is bounded like the first.
    assert!(
        closed_within(&mut stream, Duration::from_secs(3))
            .await
            .is_some()
    );
}

#[tokio::test]
async fn a_health_check_gets_through_a_flood_of_idle_sockets() {
    // Two regular places and the overflow places all held by idle sockets (each regular one
    // would idle for 30 s): the health check waits for an overflow place, whose idle holder is
    // cut after 1 s, and is answered. 300 idle sockets used to exhaust the descriptors and
    // silence /healthz.
    let address = server(Duration::from_secs(30), 2).await;
    let mut flood = Vec::new();
    for _ in 0..(2 + OVERFLOW_CONNECTIONS + 20) {
        flood.push(TcpStream::connect(address).await.unwrap());
    }
    tokio::time::sleep(Duration::from_millis(100)).await;
    let status = get(address, "/healthz", Duration::from_secs(5)).await;
    assert_eq!(status.as_deref(), Some("HTTP/1.1 200 OK"));
    drop(flood);
}

#[tokio::test]
async fn a_client_that_sends_its_whole_body_first_hears_the_413() {
    // 17 MiB declared and sent in full before reading, as Python's urllib does. The server
    // answered from the Content-Length and closed: the client's write broke (EPIPE) and it
    // never read the 413. Now the body is read and dropped first.
    let address = server(Duration::from_secs(10), 64).await;
    let status = tokio::task::spawn_blocking(move || {
        use std::io::{Read, Write};
        let mut stream = std::net::TcpStream::connect(address).unwrap();
        let body = vec![b' '; 17 * 1024 * 1024];
        write!(
            stream,
            "POST /v1/analyses HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\r\n",
            body.len()
        )
        .unwrap();
        stream.write_all(&body).expect("the whole body is taken");
        let mut answer = Vec::new();
        let mut buffer = [0u8; 4096];
        // The status line and headers are enough.
        while !answer.windows(4).any(|window| window == b"\r\n\r\n") {
            let read = stream.read(&mut buffer).unwrap();
            assert!(read > 0, "closed before the answer");
            answer.extend_from_slice(&buffer[..read]);
        }
        String::from_utf8_lossy(&answer).lines().next().unwrap().to_owned()
    })
    .await
    .unwrap();
    assert_eq!(status, "HTTP/1.1 413 Payload Too Large");
}

#[tokio::test]
async fn a_client_that_stops_reading_is_cut_and_its_answer_freed() {
    // 2 000 copies of a paper item: a ~21 MB answer, far more than loopback buffers hold. The
    // client reads the first bytes, then nothing for 3 s. hyper has no write timeout, so the
    // answer used to wait in memory for as long as the client kept the socket open; with a
    // 500 ms write-stall timeout the connection is cut, and what the client reads afterwards
    // ends short of the declared length.
    let address = server(Duration::from_secs(10), 64).await;
    let mut request: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/openapi/examples/paper-21000teu.json"
        ))
        .unwrap(),
    )
    .unwrap();
    let item = request["cargo"][0].clone();
    request["cargo"] = (0..2_000)
        .map(|index| {
            let mut copy = item.clone();
            copy["id"] = serde_json::json!(format!("item-{index}"));
            copy
        })
        .collect();
    let body = serde_json::to_vec(&request).unwrap();
    let mut stream = TcpStream::connect(address).await.unwrap();
    stream
        .write_all(
            format!(
                "POST /v1/analyses HTTP/1.1\r\nhost: x\r\ncontent-type: application/json\r\ncontent-length: {}\r\n\r\n",
                body.len()
            )
            .as_bytes(),
        )
        .await
        .unwrap();
    stream.write_all(&body).await.unwrap();
    // The first bytes of the answer (a test build computes for a while), then no reading.
    let mut received = Vec::new();
    let mut buffer = vec![0u8; 1 << 16];
    let first = tokio::time::timeout(Duration::from_secs(60), stream.read(&mut buffer))
        .await
        .expect("no answer within 60 s")
        .unwrap();
    received.extend_from_slice(&buffer[..first]);
    tokio::time::sleep(Duration::from_secs(3)).await;
    loop {
        match tokio::time::timeout(Duration::from_secs(5), stream.read(&mut buffer)).await {
            Ok(Ok(0) | Err(_)) => break,
            Ok(Ok(read)) => received.extend_from_slice(&buffer[..read]),
            Err(_) => panic!("the connection is still open after 8 s"),
        }
    }
    let text = String::from_utf8_lossy(&received[..received.len().min(4096)]).to_lowercase();
    let declared: usize = text
        .lines()
        .find_map(|line| line.strip_prefix("content-length: "))
        .and_then(|value| value.trim().parse().ok())
        .expect("a content-length in the answer's head");
    assert!(declared > 10_000_000, "{declared}");
    assert!(
        received.len() < declared,
        "{} of {declared} bytes",
        received.len()
    );
}

#[tokio::test]
async fn malformed_requests_and_cut_connections_are_counted() {
    // hyper answers a malformed request line (400) and an overlong URI (414) itself, before
    // any route: they were missing from /metrics. A socket that sends nothing is cut at the
    // header-read timeout and counted too.
    let address = server(Duration::from_millis(300), 64).await;
    for request in [
        b"NOT HTTP AT ALL\r\n\r\n".to_vec(),
        format!("GET /{} HTTP/1.1\r\nhost: x\r\n\r\n", "a".repeat(100_000)).into_bytes(),
    ] {
        let mut stream = TcpStream::connect(address).await.unwrap();
        let _ = stream.write_all(&request).await;
        let mut answer = Vec::new();
        let _ = tokio::time::timeout(Duration::from_secs(3), stream.read_to_end(&mut answer)).await;
    }
    let mut idle = TcpStream::connect(address).await.unwrap();
    assert!(
        closed_within(&mut idle, Duration::from_secs(3))
            .await
            .is_some()
    );
    let mut text = String::new();
    for _ in 0..20 {
        text = get_body(address, "/metrics").await;
        if text.contains("reason=\"header_read_timeout\"") {
            break;
        }
        tokio::time::sleep(Duration::from_millis(100)).await;
    }
    for line in [
        "seafast_http_requests_total{route=\"protocol\",status=\"400\"} 1",
        "seafast_http_requests_total{route=\"protocol\",status=\"414\"} 1",
        "seafast_connections_cut_total{reason=\"header_read_timeout\"}",
    ] {
        assert!(text.contains(line), "{line} missing from\n{text}");
    }
}

/// The whole answer (head and body) to a GET of `path` on a new connection.
async fn get_body(address: SocketAddr, path: &str) -> String {
    let mut stream = TcpStream::connect(address).await.unwrap();
    stream
        .write_all(
            format!("GET {path} HTTP/1.1\r\nhost: x\r\nconnection: close\r\n\r\n").as_bytes(),
        )
        .await
        .unwrap();
    let mut answer = String::new();
    stream.read_to_string(&mut answer).await.unwrap();
    answer
}
