//! `dpcap submit` and `dpcap results`: the service's client on the command line.

use std::io::{BufRead, BufReader};

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressStyle};
use serde_json::Value;

fn agent() -> ureq::Agent {
    ureq::Agent::config_builder()
        .http_status_as_error(false)
        .build()
        .into()
}

/// The body of a response, or the problem's detail as the error.
fn json_or_problem(
    response: Result<ureq::http::Response<ureq::Body>, ureq::Error>,
    what: &str,
) -> Result<Value> {
    let response = response.with_context(|| format!("{what}: cannot reach the server"))?;
    let status = response.status().as_u16();
    let text = response
        .into_body()
        .read_to_string()
        .with_context(|| format!("{what}: reading the answer"))?;
    let doc: Value = serde_json::from_str(&text).unwrap_or(Value::String(text));
    if status >= 400 {
        let detail = doc["detail"]
            .as_str()
            .map_or_else(|| doc.to_string(), str::to_string);
        bail!("{what}: {status} {detail}");
    }
    Ok(doc)
}

fn text_or_problem(
    response: Result<ureq::http::Response<ureq::Body>, ureq::Error>,
    what: &str,
) -> Result<String> {
    let response = response.with_context(|| format!("{what}: cannot reach the server"))?;
    let status = response.status().as_u16();
    let text = response.into_body().read_to_string()?;
    if status >= 400 {
        let doc: Value = serde_json::from_str(&text).unwrap_or(Value::Null);
        bail!(
            "{what}: {status} {}",
            doc["detail"].as_str().unwrap_or(&text)
        );
    }
    Ok(text)
}

/// Submits a job document and follows its events with a progress bar; returns the final job.
pub fn submit(server: &str, job: &Value, follow: bool, token: Option<&str>) -> Result<Value> {
    let url = format!("{}/api/v1/jobs", server.trim_end_matches('/'));
    let mut request = agent()
        .post(&url)
        .header("content-type", "application/json");
    if let Some(token) = token {
        request = request.header("authorization", format!("Bearer {token}"));
    }
    let accepted = json_or_problem(request.send(job.to_string()), "submitting")?;
    let Some(id) = accepted["id"].as_i64() else {
        bail!("the server answered without a job id: {accepted}")
    };
    eprintln!(
        "job {id} accepted: {} cases, {} of them with results already",
        accepted["total"], accepted["reused"]
    );
    if !follow {
        return Ok(accepted);
    }
    let bar = ProgressBar::new(accepted["total"].as_u64().unwrap_or(0));
    if let Ok(style) =
        ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} cases {msg}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    let events = format!("{url}/{id}/events");
    let response = agent().get(&events).call().context("following the job")?;
    let mut last = accepted;
    for line in BufReader::new(response.into_body().into_reader()).lines() {
        let line = line.context("reading the event stream")?;
        if let Some(data) = line.strip_prefix("data: ")
            && let Ok(doc) = serde_json::from_str::<Value>(data)
        {
            bar.set_position(doc["progress"]["done"].as_u64().unwrap_or(0));
            bar.set_message(doc["status"].as_str().unwrap_or("").to_string());
            last = doc;
        }
    }
    bar.finish();
    Ok(last)
}

pub enum Wanted {
    Polar,
    Level3,
    Cases,
    TimeSeries(i64),
}

/// A finished job's polar, Level 3 report, cases or one case's time series, as the server gives
/// them.
pub fn results(server: &str, job: i64, wanted: Wanted, csv: bool) -> Result<String> {
    let base = format!("{}/api/v1/jobs/{job}", server.trim_end_matches('/'));
    let format = if csv { "?format=csv" } else { "" };
    let url = match wanted {
        Wanted::Polar => format!("{base}/polar{format}"),
        Wanted::Level3 => format!("{base}/level3{format}"),
        Wanted::Cases => format!("{base}/cases"),
        Wanted::TimeSeries(case) => format!("{base}/cases/{case}/timeseries{format}"),
    };
    text_or_problem(agent().get(&url).call(), "results")
}
