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
