# Run Seafast locally:  docker compose -f docker/compose.yaml up --build
services:
  seafast:
    build:
      context: ..                    # repository root
      dockerfile: docker/Dockerfile  # relative to the context
    ports:
      - "8080:8080"
    environment:
      SEAFAST_LISTEN: "0.0.0.0:8080"
      # Example: allow a front end served on port 3000 to call the API.
      SEAFAST_CORS_ALLOWED_ORIGINS: "http://localhost:3000"
    restart: unless-stopped
