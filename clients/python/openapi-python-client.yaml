# openapi-python-client's configuration for dpcap_client.generated (regenerate.py runs it; the
# suite regenerates from the server's own document and fails on any difference).
# Parquet answers and the hindcast upload's CSV body as raw bytes (the hand layer reads them).
content_type_overrides:
  application/vnd.apache.parquet: application/octet-stream
  text/csv: application/octet-stream
# no formatter run after generation: the output depends on the pinned generator alone
post_hooks: []
