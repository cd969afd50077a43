# The public entry point: the only Service robots reach; it balances over the model pods.
# Auth and TLS are required: create the secrets first (README, "Kubernetes"), or the pods wait for them:
#   kubectl create secret generic anypart-token --from-literal=token=$(openssl rand -hex 24)
#   kubectl create secret generic anypart-internal --from-literal=token=$(openssl rand -hex 24)
#   kubectl create secret tls anypart-tls --cert=server.crt --key=server.key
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
      securityContext: {runAsNonRoot: true, runAsUser: 10001, fsGroup: 10001, seccompProfile: {type: RuntimeDefault}}
      containers:
        - name: orchestrator
          securityContext: {allowPrivilegeEscalation: false, readOnlyRootFilesystem: true, capabilities: {drop: [ALL]}}
          image: anypart/orchestrator:0.1.0  # pinned: the release these manifests were written for
          args: ["--host", "0.0.0.0", "--port", "50051"]
          ports: [{name: grpc, containerPort: 50051}]
          env:
            - {name: ANYPART_DETECTOR_ADDR, value: "dns:///anypart-detector:50052"}
            - {name: ANYPART_SEGMENTER_ADDR, value: "dns:///anypart-segmenter:50053"}
            - {name: ANYPART_GRASP_ADDR, value: "dns:///anypart-grasp:50054"}
            - name: ANYPART_TOKEN  # callers of the public port (required: no secret, no pod)
              valueFrom: {secretKeyRef: {name: anypart-token, key: token}}
            - name: ANYPART_INTERNAL_TOKEN
              valueFrom: {secretKeyRef: {name: anypart-internal, key: token}}
            - {name: ANYPART_TLS_CERT, value: /tls/tls.crt}
            - {name: ANYPART_TLS_KEY, value: /tls/tls.key}
            # plaintext on the pod's 127.0.0.1 only, for the probes below (the public port is TLS)
            - {name: ANYPART_LOOPBACK_PORT, value: "50061"}
          resources:
            requests: {cpu: 250m, memory: 256Mi}
            limits: {memory: 1Gi}
          readinessProbe:
            exec: {command: ["python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:50061"]}
            periodSeconds: 5
            timeoutSeconds: 4
          livenessProbe:
            exec: {command: ["python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:50061"]}
            periodSeconds: 20
            timeoutSeconds: 4
          volumeMounts:
            - {name: tls, mountPath: /tls, readOnly: true}
            - {name: tmp, mountPath: /tmp}
      volumes:
        - name: tls
          secret: {secretName: anypart-tls, defaultMode: 0440}
        - name: tmp
          emptyDir: {medium: Memory, sizeLimit: 64Mi}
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
---
apiVersion: policy/v1
kind: PodDisruptionBudget
metadata:
  name: anypart-orchestrator
spec:
  minAvailable: 1
  selector:
    matchLabels: {app.kubernetes.io/name: anypart, app.kubernetes.io/component: orchestrator}
