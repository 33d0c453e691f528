//! dpcap worker: joins zenoh, takes simulation cases, runs them on its cores and returns the
//! results. It arrives with the service; until then the model runs in-process through
//! `dpcap-shared`.
