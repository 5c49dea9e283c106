# openapi-python-client settings for the generated client (scripts/check-clients.sh).
project_name_override: seafast-client
package_name_override: seafast_client
