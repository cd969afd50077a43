# Only the orchestrator may call the model services (detector, segmenter, grasp): every other pod is
# refused at the network, and the services also require the internal bearer token (anypart-internal).
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: anypart-models-from-orchestrator-only
  labels: {app.kubernetes.io/name: anypart}
spec:
  podSelector:
    matchExpressions:
      - {key: app.kubernetes.io/component, operator: In, values: [detector, segmenter, grasp]}
  policyTypes: [Ingress]
  ingress:
    - from:
        - podSelector:
            matchLabels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
      ports:
        - {protocol: TCP, port: 50052}
        - {protocol: TCP, port: 50053}
        - {protocol: TCP, port: 50054}
---
# The orchestrator: robots reach its gRPC port (TLS, token) from anywhere the cluster routes; it reaches only
# the model services and DNS.
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: anypart-orchestrator
  labels: {app.kubernetes.io/name: anypart}
spec:
  podSelector:
    matchLabels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
  policyTypes: [Ingress, Egress]
  ingress:
    - ports: [{protocol: TCP, port: 50051}]
  egress:
    - to:
        - podSelector:
            matchExpressions:
              - {key: app.kubernetes.io/component, operator: In, values: [detector, segmenter, grasp]}
      ports:
        - {protocol: TCP, port: 50052}
        - {protocol: TCP, port: 50053}
        - {protocol: TCP, port: 50054}
    - ports: [{protocol: UDP, port: 53}, {protocol: TCP, port: 53}]
---
# The model services answer the orchestrator and start no connection of their own (weights come from the
# read-only volume; no hub).
apiVersion: networking.k8s.io/v1
kind: NetworkPolicy
metadata:
  name: anypart-models-no-egress
  labels: {app.kubernetes.io/name: anypart}
spec:
  podSelector:
    matchExpressions:
      - {key: app.kubernetes.io/component, operator: In, values: [detector, segmenter, grasp]}
  policyTypes: [Egress]
  egress:
    - ports: [{protocol: UDP, port: 53}, {protocol: TCP, port: 53}]
