//! The HTTP floor for the load harness: an axum server that answers every POST with a fixed
//! JSON body read from a file, so Seafast's throughput can be compared with HTTP alone.
//!
//! `cargo run --release --example bare -- 127.0.0.1:18090 response.json`

use axum::Router;
use axum::body::Bytes;
use axum::extract::DefaultBodyLimit;
use axum::http::header;
use axum::routing::post;

#[tokio::main]
async fn main() -> std::io::Result<()> {
    let mut arguments = std::env::args().skip(1);
    let (Some(address), Some(file)) = (arguments.next(), arguments.next()) else {
        eprintln!("usage: bare ADDRESS RESPONSE_FILE");
        std::process::exit(2);
    };
    let body: &'static str = std::fs::read_to_string(file)?.leak();
    // Like Seafast, read the whole request (unread, a large one made hyper close the
    // connection, which wrk counted as errors) and accept large bodies (axum's default limit
    // is 2 MiB).
    let app = Router::new()
        .fallback(post(move |_request: Bytes| async move {
            ([(header::CONTENT_TYPE, "application/json")], body)
        }))
        .layer(DefaultBodyLimit::disable());
    let listener = tokio::net::TcpListener::bind(address).await?;
    axum::serve(listener, app).await
}
