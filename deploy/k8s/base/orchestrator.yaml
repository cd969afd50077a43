# The public entry point: the only Service robots reach; it balances over the model pods.
apiVersion: apps/v1
kind: Deployment
metadata:
  name: anypart-orchestrator
  labels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
spec:
  replicas: 2
  selector:
    matchLabels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
  template:
    metadata:
      labels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
    spec:
      securityContext: {runAsNonRoot: true, runAsUser: 10001}
      containers:
        - name: orchestrator
          image: anypart/orchestrator:latest
          args: ["--host", "0.0.0.0", "--port", "50051"]
          ports: [{name: grpc, containerPort: 50051}]
          env:
            - {name: ANYPART_DETECTOR_ADDR, value: "dns:///anypart-detector:50052"}
            - {name: ANYPART_SEGMENTER_ADDR, value: "dns:///anypart-segmenter:50053"}
            - {name: ANYPART_GRASP_ADDR, value: "dns:///anypart-grasp:50054"}
            - name: ANYPART_TOKEN
              valueFrom: {secretKeyRef: {name: anypart-token, key: token, optional: true}}
            - name: ANYPART_INTERNAL_TOKEN
              valueFrom: {secretKeyRef: {name: anypart-internal, key: token}}
          resources:
            requests: {cpu: 250m, memory: 256Mi}
            limits: {memory: 1Gi}
          readinessProbe: {grpc: {port: 50051}, periodSeconds: 5}
          livenessProbe: {grpc: {port: 50051}, periodSeconds: 20}
---
apiVersion: v1
kind: Service
metadata:
  name: anypart
  labels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
spec:
  type: ClusterIP
  selector: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
  ports: [{name: grpc, port: 50051, targetPort: grpc}]
